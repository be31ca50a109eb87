#include "core/forward_scoring.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/materials.h"
#include "core/option_check.h"

namespace diffloc {

bool ForwardOptions::IsValid(std::string* error) const {
  const OptionCheck c(error);
  return c.InRange("forward_max_order", max_order, 0, 4) &&
         c.InRange("forward_max_reflections", max_reflections, 0, 4) &&
         c.InRange("forward_max_diffractions", max_diffractions, 0, 2) &&
         c.InRange("forward_max_order_two_diffractions", max_order_two_diffractions, 2, 4) &&
         c.InRange("forward_surface_tolerance_m", surface_tolerance_m, 0, 0.5) &&
         c.InRange("forward_dynamic_range_db", dynamic_range_db, 0, 120, true) &&
         c.InRange("forward_hop_frame_ms", hop_frame_ms, 0, 1000, true) &&
         c.InRange("forward_onset_frame_ms", onset_frame_ms, 0, 1000, true) &&
         c.InRange("forward_merge_db", merge_db, 0, 60) &&
         c.InRange("forward_strong_db", strong_db, 0, 60) &&
         c.InRange("forward_heard_count", heard_count, 0, 64) &&
         c.InRange("forward_epsilon_miss", epsilon_miss, 0, 10, true);
}

namespace {

constexpr int kFirstLevelBand = 3, kLastLevelBand = 6;  // the 500 Hz .. 4 kHz octaves

Mesh WithKnownMaterials(Mesh mesh) {
  ReplaceUnknownMaterials(&mesh.material_names, "plaster");
  return mesh;
}

PathOptions EngineOptions(const ForwardOptions& options, double speed_of_sound) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("forward scoring options: " + why);
  PathOptions p;
  p.max_order = options.max_order;
  p.max_reflections = options.max_reflections;
  p.max_diffractions = options.max_diffractions;
  p.max_order_two_diffractions = options.max_order_two_diffractions;
  p.speed_of_sound = speed_of_sound;
  p.surface_tolerance_m = options.surface_tolerance_m;
  p.first_gain_band = kFirstLevelBand;
  p.last_gain_band = kLastLevelBand;
  p.fast_gains = true;
  return p;
}

}  // namespace

template <typename Match>
double ForwardWindow::ReferenceDelay(const std::vector<PredictedArrival>& predicted,
                                     const Match& match) const {
  double earliest = std::numeric_limits<double>::infinity();
  for (const PredictedArrival& p : predicted) earliest = std::min(earliest, p.delay_s);
  if (!model_->options().reference_heard_first || !first_heard_) return earliest;
  double best = -1, delay = earliest;
  for (const PredictedArrival& p : predicted) {
    const double m = match(first_heard_->direction, p.direction);
    if (m > best + 1e-12 || (m > best - 1e-12 && p.delay_s < delay)) {
      best = m;
      delay = p.delay_s;
    }
  }
  return delay;
}

void MergeSimultaneousArrivals(std::vector<PredictedArrival>* arrivals, double frame_s,
                               double merge_db) {
  std::vector<PredictedArrival>& out = *arrivals;
  const std::size_t n = out.size();
  std::vector<std::size_t> members;
  for (std::size_t k = 0; k < n; ++k) {
    if (out[k].group >= 0) continue;
    members.assign(1, k);
    for (std::size_t j = k + 1; j < n; ++j)
      if (out[j].group < 0 && std::abs(out[j].delay_s - out[k].delay_s) < frame_s &&
          out[j].level_db >= out[k].level_db - merge_db)
        members.push_back(j);
    if (members.size() < 2) continue;
    PredictedArrival merged;
    merged.merged = true;
    Vec3 sum = Vec3::Zero();
    double energy = 0;
    merged.delay_s = out[k].delay_s;
    for (std::size_t j : members) {
      const double e = std::pow(10.0, out[j].level_db / 10.0);
      sum += e * out[j].direction;
      energy += e;
      merged.delay_s = std::min(merged.delay_s, out[j].delay_s);
    }
    if (!(sum.norm() > 1e-9)) continue;  // opposite directions: no single phantom
    merged.group = static_cast<int>(out.size());
    for (std::size_t j : members) out[j].group = merged.group;
    merged.direction = sum.normalized();
    merged.level_db = 10.0 * std::log10(energy);
    out.push_back(merged);
  }
}

ForwardModel::ForwardModel(const Mesh& mesh, const ForwardOptions& options, double speed_of_sound)
    : options_(options),
      finder_(std::make_unique<PathFinder>(WithKnownMaterials(mesh),
                                           EngineOptions(options, speed_of_sound))) {}

std::vector<PredictedArrival> ForwardModel::Predict(const Vec3& x,
                                                    const PathFinder::ReceiverSide& side,
                                                    double frame_s) const {
  // The engine computes the gains in the octaves a DOA front end listens to (500 Hz–4 kHz), and
  // its levels are theirs.
  const std::vector<PathArrival> paths =
      finder_->StrongestArrivals(x, side, options_.dynamic_range_db);
  std::vector<PredictedArrival> out;
  out.reserve(paths.size());
  for (const PathArrival& p : paths) out.push_back({p.arrival_dir, p.delay_s, p.level_db});
  MergeSimultaneousArrivals(&out, frame_s, options_.merge_db);
  return out;
}

ForwardWindow::SharedSide ForwardWindow::Prepare(const ForwardModel& model, const Vec3& array) {
  return std::make_shared<const PathFinder::ReceiverSide>(model.paths().Prepare(array));
}

ForwardWindow::ForwardWindow(const ForwardModel& model, const Vec3& array,
                             std::vector<ObservedArrival> observed,
                             const ForwardScoreConstants& constants)
    : ForwardWindow(model, Prepare(model, array), std::move(observed), constants) {}

ForwardWindow::ForwardWindow(const ForwardModel& model, SharedSide side,
                             std::vector<ObservedArrival> observed,
                             const ForwardScoreConstants& constants,
                             std::optional<std::vector<ObservedArrival>> heard)
    : model_(&model),
      side_(std::move(side)),
      observed_(std::move(observed)),
      heard_(std::move(heard)),
      constants_(constants) {
  bool delays = false;
  for (const ObservedArrival& o : observed_) {
    delays |= o.tau_s.has_value();
    // The first heard arrival: the strongest of those at τ = 0.
    if (o.tau_s && *o.tau_s <= 0 && (!first_heard_ || o.energy > first_heard_->energy))
      first_heard_ = o;
  }
  frame_s_ = 1e-3 * (delays ? model.options().onset_frame_ms : model.options().hop_frame_ms);
}

std::vector<PredictedArrival> ForwardWindow::Predict(const Vec3& x) const {
  return model_->Predict(x, *side_, frame_s_);
}

double ForwardWindow::LogLikelihood(const Vec3& x) const { return LogLikelihood(Predict(x)); }

double ForwardWindow::LogLikelihood(const std::vector<PredictedArrival>& predicted) const {
  const ForwardOptions& o = model_->options();
  const double two_sigma2 = 2 * constants_.sigma_theta_rad * constants_.sigma_theta_rad;
  // The direction match exp(−∠² / 2σ_θ²) increases with the directions' dot product: where it
  // alone is maximised, the largest dot product gives the largest match (one acos and one exp per
  // observation, not per pair).
  auto match_of_dot = [&](double dot) {
    const double angle = std::acos(std::clamp(dot, -1.0, 1.0));
    return std::exp(-angle * angle / two_sigma2);
  };
  auto match = [&](const Vec3& a, const Vec3& b) { return match_of_dot(a.dot(b)); };
  double strongest = -std::numeric_limits<double>::infinity();
  for (const PredictedArrival& p : predicted)
    if (!p.merged) strongest = std::max(strongest, p.level_db);
  // Observed delays count from the burst's first heard arrival (τ = 0), which need not be the
  // first predicted one: the front end misses a weak early path (a double diffraction 12 dB
  // below the ceiling's reflection behind the paper room's box). The predicted arrival that
  // best matches the heard first arrival's direction is the reference (`reference_delay_s`).
  const double first_s = ReferenceDelay(predicted, match);
  double log_l = 0;
  // Every observed arrival should be explained.
  for (const ObservedArrival& obs : observed_) {
    double best = 0;
    if (obs.tau_s) {
      for (const PredictedArrival& p : predicted) {
        const double r = *obs.tau_s - (p.delay_s - first_s);
        const double h =
            (constants_.epsilon_tau +
             std::exp(-r * r / (2 * constants_.sigma_tau_s * constants_.sigma_tau_s))) /
            (1 + constants_.epsilon_tau);
        best = std::max(best, match(obs.direction, p.direction) * h);
      }
    } else if (!predicted.empty()) {
      double dot = -1;
      for (const PredictedArrival& p : predicted)
        dot = std::max(dot, obs.direction.dot(p.direction));
      best = match_of_dot(dot);
    }
    log_l += std::log(constants_.epsilon + best);
  }
  // Every strong predicted arrival should have been heard.
  const std::vector<ObservedArrival>& heard_arrivals = heard_ ? *heard_ : observed_;
  int must_hear = o.heard_count;  // the predictions come strongest first
  for (const PredictedArrival& p : predicted) {
    if (p.merged || p.level_db < strongest - o.strong_db || must_hear-- <= 0) continue;
    double dot = -1;
    for (const ObservedArrival& obs : heard_arrivals) {
      dot = std::max(dot, obs.direction.dot(p.direction));
      if (p.group >= 0) dot = std::max(dot, obs.direction.dot(predicted[p.group].direction));
    }
    const double heard = heard_arrivals.empty() ? 0.0 : match_of_dot(dot);
    log_l += std::log((o.epsilon_miss + heard) / (1 + o.epsilon_miss));
  }
  return log_l;
}

}  // namespace diffloc
