#include "bench/eval/figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "bench/eval/arrival_classification.h"
#include "bench/eval/error_time_figure.h"
#include "bench/eval/experiment.h"
#include "bench/eval/paper_numbers.h"
#include "bench/eval/suite.h"
#include "core/csv.h"
#include "core/error.h"
#include "scenarios/localizer_preset.h"
#include "core/string_format.h"
#include "core/text_file.h"
#include "core/wedge.h"
#include "render/plot.h"
#include "render/scene.h"

namespace diffloc {
namespace {

using render::Image;
using render::PlotSpec;
using render::Series;
using render::SeriesStyle;
namespace palette = render::palette;

// A results table as rows of column name → text.
std::vector<std::map<std::string, std::string>> ReadCsv(const std::filesystem::path& path) {
  const CsvTable table = ReadCsvFile(path);
  std::vector<std::map<std::string, std::string>> rows;
  for (const std::vector<std::string>& cells : table.rows) {
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < cells.size(); ++i) row[table.header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

double Number(const std::map<std::string, std::string>& row, const std::string& key,
              const std::filesystem::path& file) {
  const auto it = row.find(key);
  if (it == row.end()) throw InputError(file.string() + ": no column '" + key + "'");
  return CsvNumber(it->second, file.string() + ": column ", key, true);
}

std::string Title(const std::string& what, const Scenario& s, std::uint64_t seed) {
  return what + " — " + s.name + " (seed " + std::to_string(seed) + ")";
}

// One seed of a scenario through the default preset's DA-SSL up to a window in its last
// quarter that has observations: the mesh, that window's trees and particles, the estimates.
Image SceneFigure(const FigureRequest& r, bool top) {
  Scenario scenario = LoadScenario(r.scenario);
  if (r.seed) scenario.seed = r.seed;
  const PreparedScenario prepared = PrepareScenario(scenario);
  const SimulationResult sim = Simulate(scenario, prepared.true_mesh);
  OdasReadOptions odas;
  odas.hop_s = scenario.frontend_common.hop_s;
  std::vector<OdasHop> hops =
      ParseOdasSsl(WriteOdasSsl(sim.observed.Frames(), scenario.frontend_common.max_directions),
                   scenario.name, odas);
  const Trajectory poses = TrajectoryOf(sim);
  LocalizerOptions options = PresetOptions(Preset::kDiffloc);
  options.seed = 1;
  options.filter.speed_of_sound = scenario.SpeedOfSound();
  // A scene with several sources is drawn with one track per source.
  options.tracks.max_sources = static_cast<int>(scenario.sources.size());
  Localizer localizer(prepared.localizer_mesh, options);
  // The last window with directions in the last quarter of the run (or the last one at all).
  const double W = options.window_s;
  double end = 0;
  for (const OdasHop& h : hops)
    if (!h.directions.empty() && (end == 0 || h.time_s <= 0.8 * scenario.duration_s))
      end = std::floor(h.time_s / W) * W + W;
  std::vector<OdasHop> until;
  for (const OdasHop& h : hops)
    if (h.time_s < end - 1e-9) until.push_back(h);
  if (until.empty()) throw InputError(scenario.name + ": nothing was heard: no scene to draw");
  const std::vector<WindowEstimate> estimates = localizer.Run(until, poses);
  render::SceneContent content;
  content.mesh = &prepared.localizer_mesh;
  content.wedges = localizer.tracer().wedges();
  content.trees = localizer.last_trees();
  content.particles = localizer.particles();
  const bool several = scenario.sources.size() > 1;
  for (const WindowEstimate& e : estimates)
    if (e.converged) {
      content.estimates.push_back(e.position);
      if (several) content.estimate_tracks.push_back(e.source_id);
    }
  const double t = end - 0.5 * W;
  content.source = scenario.sources.front().track.At(t);
  for (std::size_t k = 1; k < scenario.sources.size(); ++k)
    content.other_sources.push_back(scenario.sources[k].track.At(t));
  content.array = RobotPoseAt(scenario, t).pose.position;
  for (const SourceSpec& source : scenario.sources)
    if (!source.track.IsStatic()) {
      content.source_tracks.emplace_back();
      for (double s = 0; s <= std::min(t, scenario.duration_s); s += 0.2)
        content.source_tracks.back().push_back(source.track.At(s));
    }
  std::string when = StringPrintf(" at t = %.1f s", t);
  content.title =
      Title(std::string(top ? "Top view" : "Perspective") + when + ", DA-SSL (N_d = 5)" +
                (several ? ", up to " + std::to_string(scenario.sources.size()) + " tracks" : ""),
            scenario, scenario.seed);
  const Box3 bounds = prepared.localizer_mesh.Bounds();
  const render::Camera camera = top ? render::Camera::TopView(bounds, r.width, r.height)
                                    : render::Camera::Perspective(bounds, r.width, r.height);
  return render::RenderScene(content, camera, render::Font());
}

// A user's mesh with what they have of the rest: the array (a pose or a track), the estimates
// of the windows with one, the true source (a point, or a track when it moves).
Image OwnSceneFigure(const FigureRequest& r, bool top) {
  const OwnData& own = *r.own;
  if (!own.mesh)
    throw InputError("render " + r.kind +
                     ": needs --scenario NAME, or --mesh FILE (with --poses/--pose, --estimates, "
                     "--truth to draw on it)");
  render::SceneContent content;
  content.mesh = &*own.mesh;
  content.wedges = ExtractWedges(*own.mesh, LocalizerOptions().tracer.wedges);
  if (own.poses) {
    // A track when the array moves more than 0.1 m (as `localize`'s answer tells them apart).
    content.array = own.poses->At(own.poses->IsFixed() ? 0.0 : own.poses->Begin()).position;
    bool moves = false;
    if (!own.poses->IsFixed())
      for (const TimedPose& p : own.poses->poses())
        moves |= (p.pose.position - *content.array).norm() > 0.1;
    if (moves) {
      for (const TimedPose& p : own.poses->poses()) content.array_track.push_back(p.pose.position);
      content.array = content.array_track.back();
    }
  }
  int estimated = 0;
  bool tracks = false;
  if (own.estimates)
    for (const WindowEstimate& e : *own.estimates) tracks |= e.source_id != 0;
  if (own.estimates)
    for (const WindowEstimate& e : *own.estimates)
      if (e.converged) {
        content.estimates.push_back(e.position);
        if (tracks) content.estimate_tracks.push_back(e.source_id);
        ++estimated;
      }
  if (own.truth && !own.truth->empty()) {
    for (int k = 0; k < TruthSourceCount(*own.truth); ++k) {
      const std::vector<TruthSample> truth = TruthOfSource(*own.truth, k);
      if (truth.empty()) continue;
      bool moves = false;
      for (const TruthSample& s : truth) moves |= (s.source - truth.front().source).norm() > 0.1;
      if (moves) {
        content.source_tracks.emplace_back();
        for (const TruthSample& s : truth) content.source_tracks.back().push_back(s.source);
      }
      if (k == 0) {
        content.source = truth.back().source;
      } else {
        content.other_sources.push_back(truth.back().source);
      }
    }
  }
  content.title = std::string(top ? "Top view" : "Perspective") + " — " + own.name;
  if (own.estimates)
    content.title += ": " + std::to_string(estimated) + " estimates of " +
                     std::to_string(own.estimates->size()) + " windows";
  const Box3 bounds = own.mesh->Bounds();
  const render::Camera camera = top ? render::Camera::TopView(bounds, r.width, r.height)
                                    : render::Camera::Perspective(bounds, r.width, r.height);
  return render::RenderScene(content, camera, render::Font());
}

// The N_d sweep (the paper's Fig. 7): error with its IQR and per-window time against N_d.
Image NdSweepFigure(const FigureRequest& r) {
  const auto file = r.results / "nd_sweep.csv", timing = r.results / "nd_sweep_timing.csv";
  const auto rows = ReadCsv(file), times = ReadCsv(timing);
  PlotSpec spec;
  spec.title = "N_d sweep (diffloc preset, median over seeds with IQR; rings: mean error)";
  spec.x_label = "N_d (diffraction rays per diffraction)";
  spec.y_label = "cut-off error (m)";
  spec.y2_label = "time per window (ms)";
  std::vector<std::string> scenarios;
  for (const auto& row : rows)
    if (row.at("preset") == "diffloc" &&
        std::find(scenarios.begin(), scenarios.end(), row.at("scenario")) == scenarios.end())
      scenarios.push_back(row.at("scenario"));
  if (scenarios.empty()) throw InputError(file.string() + ": no rows for the diffloc preset");
  int colour = 0;
  for (const std::string& name : scenarios) {
    Series e, mean, t;
    e.label = name + ": cut-off error";
    mean.label = name + ": mean error over windows with an estimate";
    mean.colour = palette::Series(colour);
    mean.style = SeriesStyle::kMarkers;
    mean.hollow = true;
    t.label = name + ": trace + filter time";
    e.colour = t.colour = palette::Series(colour++);
    e.style = SeriesStyle::kLineAndMarkers;
    t.style = SeriesStyle::kLine;
    t.width_px = 2.0;
    t.right_axis = true;
    for (const auto& row : rows) {
      if (row.at("preset") != "diffloc" || row.at("scenario") != name) continue;
      e.x.push_back(Number(row, "N_d", file));
      e.y.push_back(Number(row, "median_cutoff_error_m", file));
      e.low.push_back(Number(row, "q25_cutoff_error_m", file));
      e.high.push_back(Number(row, "q75_cutoff_error_m", file));
      mean.x.push_back(e.x.back());
      mean.y.push_back(Number(row, "median_l2_m", file));
    }
    for (const auto& row : times) {
      if (row.at("preset") != "diffloc" || row.at("scenario") != name) continue;
      t.x.push_back(Number(row, "N_d", timing));
      t.y.push_back(Number(row, "median_trace_ms", timing) +
                    Number(row, "median_filter_ms", timing));
    }
    spec.series.push_back(std::move(e));
    spec.series.push_back(std::move(mean));
    spec.series.push_back(std::move(t));
  }
  // Dashed look for time lines is not available: they are thinner and on the right axis.
  return render::RenderPlot(spec, r.width, r.height, render::Font());
}

// Per scenario, each method's cut-off error as a bar with its IQR, the share of windows with an
// estimate as a diamond on the right axis above it, and An et al.'s mean errors as rings.
Image SuiteFigure(const FigureRequest& r) {
  const auto file = r.results / "paper_suite.csv";
  const auto rows = ReadCsv(file);
  PlotSpec spec;
  spec.title = "Suite: cut-off error (bars: median, IQR) and windows with an estimate (dots)";
  spec.y_label = "cut-off error (m)";
  spec.y2_label = "windows with an estimate (%)";
  spec.y2_range = std::pair{0.0, 100.0};
  for (const auto& row : rows)
    if (std::find(spec.categories.begin(), spec.categories.end(), row.at("scenario")) ==
        spec.categories.end())
      spec.categories.push_back(row.at("scenario"));
  if (spec.categories.empty()) throw InputError(file.string() + ": no rows");
  const std::pair<const char*, const char*> methods[] = {
      {"paper", "RA-SSL"}, {"paper", "DA-SSL"}, {"diffloc", "RA-SSL"}, {"diffloc", "DA-SSL"}};
  const double width = 0.2;
  Series paper_ra{"An et al. RA-SSL / DA-SSL (mean error)",
                  {},
                  {},
                  {},
                  {},
                  palette::kBlack,
                  SeriesStyle::kMarkers};
  paper_ra.hollow = true;
  paper_ra.marker_px = 8;
  std::vector<Series> shares;
  for (int m = 0; m < 4; ++m) {
    Series s, share;
    s.label = std::string(methods[m].first) + " " + methods[m].second;
    s.colour = share.colour = palette::Series(m);
    s.style = SeriesStyle::kBars;
    s.bar_width = width * 0.9;
    s.x_offset = share.x_offset = (m - 1.5) * width;
    share.style = SeriesStyle::kMarkers;
    share.marker_px = 4;
    share.right_axis = true;
    for (std::size_t c = 0; c < spec.categories.size(); ++c) {
      for (const auto& row : rows) {
        if (row.at("scenario") != spec.categories[c] || row.at("preset") != methods[m].first ||
            row.at("method") != methods[m].second)
          continue;
        s.x.push_back(c);
        s.y.push_back(Number(row, "median_cutoff_error_m", file));
        s.low.push_back(Number(row, "q25_cutoff_error_m", file));
        s.high.push_back(Number(row, "q75_cutoff_error_m", file));
        share.x.push_back(c);
        share.y.push_back(100 * Number(row, "median_fraction_estimated", file));
      }
    }
    spec.series.push_back(std::move(s));
    shares.push_back(std::move(share));
  }
  for (Series& share : shares) spec.series.push_back(std::move(share));
  for (std::size_t c = 0; c < spec.categories.size(); ++c)
    if (const auto paper = PaperNumbers(spec.categories[c])) {
      // Beside the paper preset's bars: RA at its RA bar, DA at its DA bar.
      paper_ra.x.push_back(c - 1.5 * width);
      paper_ra.y.push_back(paper->ra);
      paper_ra.x.push_back(c - 0.5 * width);
      paper_ra.y.push_back(paper->da);
    }
  spec.series.push_back(paper_ra);
  return render::RenderPlot(spec, r.width, r.height, render::Font());
}

// Per onset: its arrivals' delays, coloured by the kind of true path each points at.
Image OnsetFigure(const FigureRequest& r) {
  Scenario scenario = LoadScenario(r.scenario);
  if (r.seed) scenario.seed = r.seed;
  if (!(scenario.frontend == "onset"))
    throw InputError(scenario.name + ": its front end is not kind onset (frontend.kind)");
  const Mesh mesh = TrueMesh(scenario);
  const SimulationResult sim = Simulate(scenario, mesh);
  const PathFinder finder(mesh, scenario.MakePathOptions());
  PlotSpec spec;
  spec.title = Title("Arrivals after each onset", scenario, scenario.seed);
  spec.x_label = "onset time (s)";
  spec.y_label = "delay after the first arrival (ms)";
  spec.y_from_zero = false;  // arrivals at 0 ms stay clear of the axis
  Series edge{"via an edge (diffraction)", {}, {}, {}, {}, palette::kVermillion,
              SeriesStyle::kMarkers};
  Series surface{"off a surface / direct", {}, {}, {}, {}, palette::kBlue, SeriesStyle::kMarkers};
  Series none{"no path within 10°", {}, {}, {}, {}, palette::kGrey, SeriesStyle::kMarkers};
  for (Series* s : {&edge, &surface, &none}) s->marker_px = 7;
  const double cos_tol = std::cos(10.0 * std::numbers::pi / 180.0);
  const double fs = sim.recording.sample_rate_hz;
  for (const Onset& o : sim.observed.onsets) {
    const double t = o.sample / fs;
    const Pose pose = RobotPoseAt(scenario, t).pose;
    const auto paths = finder.Find(scenario.sources.front().track.At(t), pose.position);
    for (const ObservedDirection& a : o.arrivals) {
      const Vec3 world = pose.orientation * a.direction;
      const PropagationPath* best = NearestPath(world, paths, cos_tol);
      Series& s = !best ? none : best->diffractions > 0 ? edge : surface;
      s.x.push_back(t);
      s.y.push_back(a.delay_ms.value_or(0.0));
    }
  }
  spec.series = {edge, surface, none};
  spec.x_range = std::pair{0.0, scenario.duration_s};
  return render::RenderPlot(spec, r.width, r.height, render::Font());
}

}  // namespace

const std::vector<std::string>& FigureKinds() {
  static const std::vector<std::string> kKinds = {
      "scene-top", "scene-perspective", "error-time", "nd-sweep", "suite", "onsets"};
  return kKinds;
}

bool FigureNeedsScenario(const std::string& kind) { return kind != "nd-sweep" && kind != "suite"; }

bool FigureTakesOwnData(const std::string& kind) {
  return kind == "scene-top" || kind == "scene-perspective" || kind == "error-time";
}

Image RenderFigure(const FigureRequest& r) {
  if (std::find(FigureKinds().begin(), FigureKinds().end(), r.kind) == FigureKinds().end()) {
    std::string all;
    for (const std::string& k : FigureKinds()) all += (all.empty() ? "" : ", ") + k;
    throw InputError("render: '" + r.kind + "' is not a figure (one of " + all + ")");
  }
  if (r.own && !r.scenario.empty())
    throw InputError("render " + r.kind +
                     ": give --scenario or your own data (--mesh, --poses, "
                     "--pose, --estimates, --truth), not both");
  if (r.own) {
    if (!FigureTakesOwnData(r.kind))
      throw InputError("render " + r.kind + ": draws from " +
                       (FigureNeedsScenario(r.kind) ? "--scenario" : "--results DIR") +
                       " only, not from --mesh/--poses/--estimates/--truth");
    if (r.kind == "error-time") return OwnErrorTimeFigure(r);
    return OwnSceneFigure(r, r.kind == "scene-top");
  }
  if (FigureNeedsScenario(r.kind) && r.scenario.empty())
    throw InputError("render " + r.kind + ": needs --scenario" +
                     (FigureTakesOwnData(r.kind)
                          ? std::string(" NAME, or your own data (") +
                                (r.kind == "error-time" ? "--estimates FILE --truth FILE"
                                                        : "--mesh FILE [--poses/--pose, "
                                                          "--estimates, --truth]") +
                                ")"
                          : std::string()));
  if (!FigureNeedsScenario(r.kind) && r.results.empty())
    throw InputError("render " + r.kind + ": needs --results DIR (a `diffloc bench` output)");
  if (r.kind == "scene-top") return SceneFigure(r, true);
  if (r.kind == "scene-perspective") return SceneFigure(r, false);
  if (r.kind == "error-time") return ErrorTimeFigure(r);
  if (r.kind == "nd-sweep") return NdSweepFigure(r);
  if (r.kind == "suite") return SuiteFigure(r);
  return OnsetFigure(r);
}

}  // namespace diffloc
