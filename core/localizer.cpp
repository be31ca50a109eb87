#include "core/localizer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/option_check.h"
#include "core/string_format.h"

namespace diffloc {

bool LocalizerOptions::IsValid(std::string* error) const {
  if (!(OptionCheck(error).Positive("window_s", window_s) && tracer.IsValid(error) &&
        filter.IsValid(error) && forward.IsValid(error) && tracks.IsValid(error)))
    return false;
  const OptionCheck c(error);
  return c.InRange("hold_s", hold_s, 0, 60);
}

namespace {
// The mesh, checked before any member is built from it.
const Mesh& NonEmpty(const Mesh& mesh) {
  if (mesh.Empty()) throw InputError("localizer: the mesh has no triangles");
  return mesh;
}

const LocalizerOptions& Checked(const LocalizerOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("localizer options: " + why);
  return options;
}
}  // namespace

Localizer::Localizer(const Mesh& mesh, const LocalizerOptions& options)
    : options_(Checked(options)),
      tracer_(NonEmpty(mesh), options.tracer),
      filter_(mesh.Bounds(), tracer_.shared_caster(), options.filter, options.seed) {
  if (UsesForward(options.filter.likelihood))
    forward_ = std::make_unique<ForwardModel>(mesh, options.forward, options.filter.speed_of_sound);
  if (options.tracks.max_sources > 1)
    tracks_ = std::make_unique<SourceTracks>(mesh.Bounds(), tracer_.shared_caster(), options.filter,
                                             options.tracks, options.seed);
}

namespace {

// The bursts' delays (DESIGN §5.5), each arrival tied to the tree its direction joined; two
// arrivals of one burst on the same tree keep the earlier delay.
std::vector<BurstDelays> BurstsOnTrees(const std::vector<WorldDirection>& directions,
                                       const std::vector<int>& tree_of) {
  std::vector<BurstDelays> bursts;
  std::vector<int> burst_index;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const WorldDirection& d = directions[i];
    if (!d.delay_ms || d.burst < 0 || tree_of[i] < 0) continue;
    if (d.burst >= static_cast<int>(burst_index.size())) burst_index.resize(d.burst + 1, -1);
    if (burst_index[d.burst] < 0) {
      burst_index[d.burst] = static_cast<int>(bursts.size());
      bursts.emplace_back();
    }
    auto& arrivals = bursts[burst_index[d.burst]].arrivals;
    bool seen = false;
    for (BurstDelays::Arrival& a : arrivals)
      if (a.tree == tree_of[i]) {
        a.tau_s = std::min(a.tau_s, *d.delay_ms * 1e-3);
        seen = true;
      }
    if (!seen) arrivals.push_back({tree_of[i], *d.delay_ms * 1e-3});
  }
  return bursts;
}

// The observed arrivals of the forward scoring (DESIGN §5.6): the trees' merged directions, with
// the delay of their burst's arrival when they carry one.
std::vector<ObservedArrival> ObservedArrivals(const std::vector<RayPathTree>& trees,
                                              const std::vector<BurstDelays>& bursts) {
  std::vector<ObservedArrival> observed;
  for (std::size_t n = 0; n < trees.size(); ++n) {
    ObservedArrival a{trees[n].direction, trees[n].energy, std::nullopt};
    for (const BurstDelays& b : bursts)
      for (const BurstDelays::Arrival& d : b.arrivals)
        if (d.tree == static_cast<int>(n) && !a.tau_s) a.tau_s = d.tau_s;
    observed.push_back(a);
  }
  return observed;
}

ForwardScoreConstants ForwardConstants(const ParticleFilterOptions& f) {
  return {f.sigma_theta_deg * std::numbers::pi / 180.0, f.epsilon, f.sigma_tau_ms * 1e-3,
          f.epsilon_tau};
}

// A held row: the reported position and cloud, nothing traced.
void CopyReport(const WindowEstimate& report, WindowEstimate* out) {
  out->converged = true;
  out->position = report.position;
  out->gv = report.gv;
  out->axis_m = report.axis_m;
  out->ess = report.ess;
}

void CopyFilterEstimate(const FilterEstimate& estimate, WindowEstimate* out) {
  out->converged = estimate.converged;
  out->position = estimate.mean;
  out->gv = estimate.gv;
  out->axis_m = estimate.axis_m;
  out->ess = estimate.ess;
}

}  // namespace

WindowEstimate Localizer::Step(double t, const Vec3& array,
                               const std::vector<WorldDirection>& directions) {
  if (tracks_) return StepSources(t, array, directions).front();
  WindowEstimate out;
  out.t = t;
  if (directions.empty()) return Held(t).front();  // silence: particles untouched
  out.has_observations = true;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> tree_of;
  std::vector<RayPathTree> trees = tracer_.Trace(array, directions, &out.counts, &tree_of);
  const std::vector<BurstDelays> bursts = BurstsOnTrees(directions, tree_of);
  const auto t1 = std::chrono::steady_clock::now();  // the forward window's set-up is filtering
  std::optional<ForwardWindow> forward;
  if (forward_)
    forward.emplace(*forward_, array, ObservedArrivals(trees, bursts),
                    ForwardConstants(options_.filter));
  const FilterEstimate estimate =
      filter_.Update(trees, array, bursts, forward ? &*forward : nullptr);
  const auto t2 = std::chrono::steady_clock::now();
  last_trees_ = std::move(trees);  // kept outside the timed span
  last_forward_ = std::move(forward);
  CopyFilterEstimate(estimate, &out);
  out.trace_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  out.filter_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  if (out.converged) last_reports_ = {out};
  return out;
}

std::vector<WindowEstimate> Localizer::Held(double t) const {
  WindowEstimate out;
  out.t = t;
  if (!(options_.hold_s > 0) || last_reports_.empty() ||
      t - last_reports_.front().t > options_.hold_s + 1e-9)
    return {out};
  std::vector<WindowEstimate> rows;
  for (const WindowEstimate& report : last_reports_) {
    WindowEstimate row = out;
    CopyReport(report, &row);
    row.source_id = report.source_id;
    rows.push_back(row);
  }
  return rows;
}

std::vector<WindowEstimate> Localizer::StepSources(double t, const Vec3& array,
                                                   const std::vector<WorldDirection>& directions) {
  if (!tracks_) return {Step(t, array, directions)};
  WindowEstimate out;
  out.t = t;
  if (directions.empty()) return Held(t);  // silence: tracks untouched
  out.has_observations = true;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> tree_of;
  std::vector<RayPathTree> trees = tracer_.Trace(array, directions, &out.counts, &tree_of);
  const std::vector<BurstDelays> bursts = BurstsOnTrees(directions, tree_of);
  const auto t1 = std::chrono::steady_clock::now();
  // Each tree's hops, one bit per hop of the window (modulo 64).
  std::vector<std::uint64_t> hops(trees.size(), 0);
  for (std::size_t i = 0; i < directions.size(); ++i)
    if (tree_of[i] >= 0 && directions[i].hop >= 0)
      hops[tree_of[i]] |= std::uint64_t{1} << (directions[i].hop % 64);
  // Under the forward likelihoods every track scores its own trees against one prepared side.
  SourceTracks::ForwardFor forward;
  if (forward_ && !trees.empty()) {
    forward = [this, side = ForwardWindow::Prepare(*forward_, array),
               heard = ObservedArrivals(trees, bursts)](
                  const std::vector<RayPathTree>& own, const std::vector<BurstDelays>& own_bursts) {
      return ForwardWindow(*forward_, side, ObservedArrivals(own, own_bursts),
                           ForwardConstants(options_.filter), heard);
    };
  }
  const std::vector<TrackEstimate> tracks =
      trees.empty() ? std::vector<TrackEstimate>{}
                    : tracks_->Update(t, trees, array, bursts, hops, forward);
  const auto t2 = std::chrono::steady_clock::now();
  last_trees_ = std::move(trees);
  out.trace_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  out.filter_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  if (tracks.empty()) return {out};
  std::vector<WindowEstimate> rows, reports;
  for (const TrackEstimate& track : tracks) {
    WindowEstimate row = out;
    CopyFilterEstimate(track.estimate, &row);
    row.source_id = track.id;
    rows.push_back(row);
    if (row.converged) reports.push_back(row);
  }
  if (!reports.empty()) last_reports_ = std::move(reports);
  return rows;
}

std::vector<WindowEstimate> Localizer::Run(
    const std::vector<OdasHop>& hops, const Trajectory& poses,
    const std::function<void(const WindowEstimate&)>& after_each) {
  std::vector<WindowEstimate> out;
  if (hops.empty()) return out;
  if (!poses.Covers(hops.front().time_s, hops.back().time_s, 0.05)) {
    std::ostringstream msg;
    msg << "the poses (" << poses.Begin() << " .. " << poses.End()
        << " s) do not cover the observations (" << hops.front().time_s << " .. "
        << hops.back().time_s << " s)";
    throw InputError(msg.str());
  }
  LocalizerStream stream(this, &poses, [&](const WindowEstimate& e) {
    out.push_back(e);
    if (after_each) after_each(out.back());
  });
  for (const OdasHop& hop : hops) stream.Add(hop);
  stream.Finish();
  return out;
}

LocalizerStream::LocalizerStream(Localizer* localizer, const Trajectory* poses, Sink sink)
    : localizer_(localizer), poses_(poses), sink_(std::move(sink)) {}

void LocalizerStream::Add(const OdasHop& hop) {
  if (!(hop.time_s >= last_t_))
    throw InputError("a hop at " + std::to_string(hop.time_s) + " s after one at " +
                     std::to_string(last_t_) + " s: hops must come in time order");
  const Pose pose = poses_->At(hop.time_s, 0.05);  // throws outside the poses
  const double W = localizer_->options().window_s;
  while (hop.time_s >= (k_ + 1) * W - 1e-12) Close();
  last_t_ = hop.time_s;
  added_ = true;
  bool delayed = false;
  for (const ArrayDirection& d : hop.directions) {
    directions_.push_back(
        {pose.orientation * d.direction, d.energy, d.delay_ms, d.delay_ms ? burst_ : -1});
    directions_.back().spread_deg = d.spread_deg;
    directions_.back().hop = hop_;
    delayed |= d.delay_ms.has_value();
  }
  burst_ += delayed;  // each object's delayed directions are one burst
  ++hop_;
}

void LocalizerStream::Finish() {
  if (!added_) return;
  // Every window up to the one the last hop's time falls in, as Run has always counted them.
  const long long windows =
      static_cast<long long>(std::floor(last_t_ / localizer_->options().window_s)) + 1;
  while (k_ < windows) Close();
}

void LocalizerStream::Close() {
  const double W = localizer_->options().window_s;
  const double begin = k_ * W;
  const double centre = begin + 0.5 * W;  // as Run has always written it (the last bit matters)
  const double clamped =
      poses_->IsFixed() ? centre : std::clamp(centre, poses_->Begin(), poses_->End());
  const std::vector<WindowEstimate> rows =
      localizer_->StepSources(centre, poses_->At(clamped).position, directions_);
  directions_.clear();
  burst_ = 0;
  hop_ = 0;
  ++k_;
  for (const WindowEstimate& row : rows) sink_(row);
}

std::string EstimatesToCsv(const std::vector<WindowEstimate>& estimates) {
  std::string csv = std::string(kEstimatesCsvHeader) + "\n";
  for (const WindowEstimate& e : estimates) {
    const std::string position = e.converged ? StringPrintf("%.4f,%.4f,%.4f,1", e.position.x(),
                                                            e.position.y(), e.position.z())
                                             : std::string(",,,0");
    csv += StringPrintf("%.3f,%s,%.6g,%.4g,%.4g,%d,%d,%d,%.4f,%.4f,%d,%d\n", e.t, position.c_str(),
                        e.gv, e.axis_m, e.ess, e.counts.direct, e.counts.reflection,
                        e.counts.diffraction, e.trace_ms, e.filter_ms, e.counts.cut, e.source_id);
  }
  return csv;
}

namespace {
// The layouts before source, and before axis_m, ess and rays_cut were added.
const char* const kEstimatesHeaderV2 =
    "t,x,y,z,converged,gv,axis_m,ess,n_direct,n_reflection,n_diffraction,trace_ms,filter_ms,"
    "rays_cut";
// Track ids count births, not tracks alive at once: any whole number below this is read.
constexpr int kTrackIdLimit = 1000001;
const char* const kEstimatesHeaderV1 =
    "t,x,y,z,converged,gv,n_direct,n_reflection,n_diffraction,trace_ms,filter_ms";
}  // namespace

std::vector<WindowEstimate> ReadEstimatesCsv(const std::filesystem::path& path) {
  const CsvTable table =
      ReadCsvFile(path, {kEstimatesCsvHeader, kEstimatesHeaderV2, kEstimatesHeaderV1});
  const bool with_source = table.header.size() > 14;
  std::vector<WindowEstimate> out;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<std::string>& f = table.rows[i];
    const std::string where = table.Where(i);
    // Columns t, x, y, z, converged come first in both layouts.
    WindowEstimate e;
    e.t = CsvNumber(f[0], where, "t");
    e.converged = CsvNumber(f[4], where, "converged") != 0;
    if (e.converged)
      e.position = Vec3(CsvNumber(f[1], where, "x"), CsvNumber(f[2], where, "y"),
                        CsvNumber(f[3], where, "z"));
    e.has_observations = true;
    if (with_source) e.source_id = CsvSourceId(f[14], where, kTrackIdLimit);
    if (!out.empty())
      CheckTimeThenSource(e.t, e.source_id, out.back().t, out.back().source_id, where);
    out.push_back(e);
  }
  return out;
}

}  // namespace diffloc
