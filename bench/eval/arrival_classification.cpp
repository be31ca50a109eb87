#include "bench/eval/arrival_classification.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

namespace diffloc {
namespace {

enum class Class { kEdge, kSurface, kUnexplained };

Class Classify(const Vec3& world_dir, const std::vector<PropagationPath>& paths,
               double cos_tolerance) {
  const PropagationPath* nearest = NearestPath(world_dir, paths, cos_tolerance);
  if (!nearest) return Class::kUnexplained;
  return nearest->diffractions > 0 ? Class::kEdge : Class::kSurface;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace

const PropagationPath* NearestPath(const Vec3& world_dir, const std::vector<PropagationPath>& paths,
                                   double cos_tolerance) {
  double best = cos_tolerance;
  const PropagationPath* nearest = nullptr;
  for (const PropagationPath& p : paths) {
    const double c = p.arrival_dir.dot(world_dir);
    if (c >= best) {
      best = c;
      nearest = &p;
    }
  }
  return nearest;
}

OnsetClasses ClassifyOnsets(const SimulationResult& simulation,
                            const std::vector<PropagationPath>& paths, double tolerance_deg) {
  OnsetClasses out;
  const double cos_tolerance = std::cos(tolerance_deg * std::numbers::pi / 180.0);
  const double fs =
      simulation.recording.sample_rate_hz > 0 ? simulation.recording.sample_rate_hz : 16000.0;
  std::vector<double> delay_errors;
  double distinct_sum = 0, arrivals_sum = 0;
  for (const Onset& onset : simulation.observed.onsets) {
    ++out.onsets;
    if (onset.arrivals.empty()) continue;
    ++out.with_arrivals;
    // The array's orientation at the onset: the pose nearest in time.
    const double t = onset.sample / fs;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    double best_dt = 1e300;
    for (const TimedPose& p : simulation.poses)
      if (std::abs(p.t - t) < best_dt) {
        best_dt = std::abs(p.t - t);
        q = p.pose.orientation;
      }
    std::vector<const PropagationPath*> matched;
    for (const ObservedDirection& a : onset.arrivals)
      matched.push_back(NearestPath(q * a.direction, paths, cos_tolerance));
    const PropagationPath* first = matched.front();
    if (!first)
      ++out.first_unexplained;
    else if (first->diffractions > 0)
      ++out.first_edge;
    else
      ++out.first_surface;
    std::vector<const PropagationPath*> distinct;
    for (std::size_t i = 0; i < matched.size(); ++i) {
      if (!matched[i]) continue;
      if (std::find(distinct.begin(), distinct.end(), matched[i]) == distinct.end())
        distinct.push_back(matched[i]);
      if (i > 0 && first && onset.arrivals[i].delay_ms)
        delay_errors.push_back(
            std::abs(*onset.arrivals[i].delay_ms - 1e3 * (matched[i]->delay_s - first->delay_s)));
    }
    distinct_sum += distinct.size();
    arrivals_sum += onset.arrivals.size();
  }
  if (out.with_arrivals > 0) {
    out.distinct_paths_mean = distinct_sum / out.with_arrivals;
    out.arrivals_mean = arrivals_sum / out.with_arrivals;
  }
  if (!delay_errors.empty()) out.delay_error_median_ms = Quantile(delay_errors, 0.5);
  return out;
}

ArrivalClasses ClassifyArrivals(const SimulationResult& simulation,
                                const std::vector<PropagationPath>& paths, double energy_threshold,
                                double tolerance_deg, double tail_s) {
  ArrivalClasses out;
  const double cos_tolerance = std::cos(tolerance_deg * std::numbers::pi / 180.0);
  const std::size_t n = std::min(simulation.observed.hops.size(), simulation.truth.size());
  const double hop = n > 1 ? simulation.truth[1].t - simulation.truth[0].t : 0.008;
  const long long tail_hops = static_cast<long long>(std::ceil(tail_s / hop));
  // Bursts: [first active hop, last active hop + tail].
  std::vector<std::pair<std::size_t, std::size_t>> bursts;
  for (std::size_t h = 0; h < n; ++h) {
    if (!simulation.truth[h].active) continue;
    if (!bursts.empty() && h <= bursts.back().second + 1) {
      bursts.back().second = h;
    } else {
      bursts.push_back({h, h});
    }
  }
  for (auto& [first, last] : bursts)
    last = std::min(n - 1, last + static_cast<std::size_t>(tail_hops));
  std::vector<bool> in_burst(n, false);
  for (const auto& [first, last] : bursts)
    for (std::size_t h = first; h <= last; ++h) in_burst[h] = true;
  auto strongest_of = [&](std::size_t h) {
    double e = 0;
    for (const ObservedDirection& d : simulation.observed.hops[h].sources)
      e = std::max(e, d.energy);
    return e;
  };
  std::vector<double> burst_energy, silent_energy;
  for (std::size_t h = 0; h < n; ++h)
    if (!in_burst[h]) silent_energy.push_back(strongest_of(h));
  out.silent_energy_p99 = Quantile(silent_energy, 0.99);
  // The onset: the first hop whose strongest peak stands out of the noise.
  const double onset_energy = std::max(
      energy_threshold, std::isfinite(out.silent_energy_p99) ? 2 * out.silent_energy_p99 : 0.0);
  // The array's orientation: the last pose at or before t (poses are in time order), identity
  // when there is none.
  auto orientation = [&](double t) {
    const auto after = std::upper_bound(simulation.poses.begin(), simulation.poses.end(), t + 1e-9,
                                        [](double time, const TimedPose& p) { return time < p.t; });
    return after == simulation.poses.begin() ? Eigen::Quaterniond::Identity()
                                             : std::prev(after)->pose.orientation;
  };
  for (const auto& [first, last] : bursts) {
    ++out.claps;
    bool first_found = false, any_edge = false;
    double burst_peak = 0;
    for (std::size_t h = first; h <= last; ++h) {
      const Eigen::Quaterniond q = orientation(simulation.truth[h].t);
      const ObservedDirection* top = nullptr;
      for (const ObservedDirection& d : simulation.observed.hops[h].sources) {
        if (!top || d.energy > top->energy) top = &d;
        if (d.energy < energy_threshold || d.direction.norm() < 1e-9) continue;
        const Class c = Classify(q * d.direction.normalized(), paths, cos_tolerance);
        ++out.directions;
        out.edge += c == Class::kEdge;
        out.surface += c == Class::kSurface;
        out.unexplained += c == Class::kUnexplained;
        any_edge = any_edge || c == Class::kEdge;
      }
      if (!top) continue;
      burst_peak = std::max(burst_peak, top->energy);
      if (!first_found && top->energy >= onset_energy) {
        first_found = true;
        const Class c = Classify(q * top->direction.normalized(), paths, cos_tolerance);
        out.first_edge += c == Class::kEdge;
        out.first_surface += c == Class::kSurface;
        out.first_unexplained += c == Class::kUnexplained;
      }
    }
    out.any_edge += any_edge;
    burst_energy.push_back(burst_peak);
  }
  out.burst_energy_median = Quantile(burst_energy, 0.5);
  return out;
}

}  // namespace diffloc
