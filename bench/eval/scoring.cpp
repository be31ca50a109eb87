#include "bench/eval/scoring.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/ospa.h"

namespace diffloc {

const TruthSample& NearestTruth(const std::vector<TruthSample>& truth, double t) {
  auto at = std::lower_bound(truth.begin(), truth.end(), t,
                             [](const TruthSample& s, double time) { return s.t < time; });
  if (at == truth.end() || (at != truth.begin() && t - (at - 1)->t < at->t - t)) --at;
  return *at;
}

namespace {

// Whether any sample of `truth` (one source's, by time) in [begin, end) is active, and how many
// of the active ones are out of line of sight.
std::pair<int, int> ActiveSamples(const std::vector<TruthSample>& truth, double begin, double end) {
  auto lo = std::lower_bound(truth.begin(), truth.end(), begin,
                             [](const TruthSample& s, double t) { return s.t < t; });
  int active = 0, nlos = 0;
  for (auto it = lo; it != truth.end() && it->t < end; ++it)
    if (it->active) {
      ++active;
      nlos += !it->los;
    }
  return {active, nlos};
}

Score Finish(Score score, double sum, double sum_nlos, double sum_cutoff, int pairs,
             int nlos_pairs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  score.mean_l2_m = pairs ? sum / pairs : nan;
  score.mean_l2_nlos_m = nlos_pairs ? sum_nlos / nlos_pairs : nan;
  score.cutoff_error_m = score.active_windows ? sum_cutoff / score.active_windows : nan;
  score.fraction_estimated =
      score.active_windows ? static_cast<double>(score.estimated_windows) / score.active_windows
                           : 0.0;
  return score;
}

// One true source: each window's term is min(error, c), or c without an estimate.
Score ScoreOneSource(const std::vector<WindowEstimate>& estimates,
                     const std::vector<TruthSample>& truth, double window_s, double cutoff_m) {
  Score score;
  score.cutoff_m = cutoff_m;
  double sum = 0, sum_nlos = 0, sum_cutoff = 0;
  for (const WindowEstimate& e : estimates) {
    ++score.windows;
    const auto [active, nlos] = ActiveSamples(truth, e.t - 0.5 * window_s, e.t + 0.5 * window_s);
    if (active == 0) continue;
    ++score.active_windows;
    const bool is_nlos = 2 * nlos > active;
    score.nlos_windows += is_nlos;
    if (!e.converged) {
      sum_cutoff += cutoff_m;
      continue;
    }
    const double error = (e.position - NearestTruth(truth, e.t).source).norm();
    ++score.estimated_windows;
    sum += error;
    sum_cutoff += std::min(error, cutoff_m);
    if (is_nlos) {
      ++score.nlos_estimated;
      sum_nlos += error;
    }
  }
  score = Finish(score, sum, sum_nlos, sum_cutoff, score.estimated_windows, score.nlos_estimated);
  score.per_source = {{score.active_windows, score.estimated_windows, score.cutoff_error_m}};
  return score;
}

// Several true sources: each window's term is its OSPA (order 1, cut-off c).
Score ScoreSeveralSources(const std::vector<WindowEstimate>& estimates,
                          const std::vector<TruthSample>& truth, double window_s, double cutoff_m) {
  const int sources = TruthSourceCount(truth);
  std::vector<std::vector<TruthSample>> of(sources);
  for (int k = 0; k < sources; ++k) of[k] = TruthOfSource(truth, k);
  Score score;
  score.cutoff_m = cutoff_m;
  score.per_source.resize(sources);
  std::vector<double> source_sum(sources, 0.0);
  double sum = 0, sum_nlos = 0, sum_cutoff = 0;
  int pairs = 0, nlos_pairs = 0;
  for (std::size_t i = 0; i < estimates.size();) {
    // One window: the estimates that share its centre.
    const double t = estimates[i].t;
    std::vector<Vec3> found;
    for (; i < estimates.size() && estimates[i].t == t; ++i)
      if (estimates[i].converged) found.push_back(estimates[i].position);
    ++score.windows;
    std::vector<Vec3> truths;
    std::vector<int> ids;
    std::vector<bool> nlos_of;
    int active_samples = 0, nlos_samples = 0;
    for (int k = 0; k < sources; ++k) {
      if (of[k].empty()) continue;
      const auto [active, nlos] = ActiveSamples(of[k], t - 0.5 * window_s, t + 0.5 * window_s);
      if (active == 0) continue;
      truths.push_back(NearestTruth(of[k], t).source);
      ids.push_back(k);
      nlos_of.push_back(2 * nlos > active);
      active_samples += active;
      nlos_samples += nlos;
    }
    if (truths.empty()) continue;
    ++score.active_windows;
    const bool is_nlos = 2 * nlos_samples > active_samples;
    score.nlos_windows += is_nlos;
    if (!found.empty()) {
      ++score.estimated_windows;
      score.nlos_estimated += is_nlos;
    }
    const OspaResult ospa = Ospa(found, truths, cutoff_m, 1.0);
    sum_cutoff += ospa.distance;
    for (std::size_t j = 0; j < truths.size(); ++j) {
      Score::PerSource& per = score.per_source[ids[j]];
      ++per.active_windows;
      source_sum[ids[j]] += ospa.error_of_truth[j];
      if (ospa.estimate_of_truth[j] < 0) continue;
      ++per.assigned_windows;
      const double error = (found[ospa.estimate_of_truth[j]] - truths[j]).norm();
      sum += error;
      ++pairs;
      if (nlos_of[j]) {
        sum_nlos += error;
        ++nlos_pairs;
      }
    }
  }
  for (int k = 0; k < sources; ++k)
    score.per_source[k].cutoff_error_m = score.per_source[k].active_windows
                                             ? source_sum[k] / score.per_source[k].active_windows
                                             : std::numeric_limits<double>::quiet_NaN();
  return Finish(score, sum, sum_nlos, sum_cutoff, pairs, nlos_pairs);
}

}  // namespace

Score ScoreEstimates(const std::vector<WindowEstimate>& estimates,
                     const std::vector<TruthSample>& truth, double window_s, double cutoff_m) {
  if (TruthSourceCount(truth) > 1) return ScoreSeveralSources(estimates, truth, window_s, cutoff_m);
  return ScoreOneSource(estimates, truth, window_s, cutoff_m);
}

void CheckCutoff(double cutoff_m, const std::string& option) {
  if (std::isfinite(cutoff_m) && cutoff_m > 0) return;
  std::ostringstream text;
  text << option << " = " << cutoff_m << ": must be a finite distance above 0 m";
  throw InputError(text.str());
}

double Improvement(double error_ra, double error_da) { return error_ra / error_da - 1.0; }

}  // namespace diffloc
