#include "bench/eval/scoring.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace diffloc {

const TruthSample& NearestTruth(const std::vector<TruthSample>& truth, double t) {
  auto at = std::lower_bound(truth.begin(), truth.end(), t,
                             [](const TruthSample& s, double time) { return s.t < time; });
  if (at == truth.end() || (at != truth.begin() && t - (at - 1)->t < at->t - t)) --at;
  return *at;
}

Score ScoreEstimates(const std::vector<WindowEstimate>& estimates,
                     const std::vector<TruthSample>& truth, double window_s, double cutoff_m) {
  Score score;
  score.cutoff_m = cutoff_m;
  double sum = 0, sum_nlos = 0, sum_cutoff = 0;
  for (const WindowEstimate& e : estimates) {
    ++score.windows;
    const double begin = e.t - 0.5 * window_s, end = e.t + 0.5 * window_s;
    auto lo = std::lower_bound(truth.begin(), truth.end(), begin,
                               [](const TruthSample& s, double t) { return s.t < t; });
    int active = 0, nlos = 0;
    for (auto it = lo; it != truth.end() && it->t < end; ++it)
      if (it->active) {
        ++active;
        nlos += !it->los;
      }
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
  const double nan = std::numeric_limits<double>::quiet_NaN();
  score.mean_l2_m = score.estimated_windows ? sum / score.estimated_windows : nan;
  score.mean_l2_nlos_m = score.nlos_estimated ? sum_nlos / score.nlos_estimated : nan;
  score.cutoff_error_m = score.active_windows ? sum_cutoff / score.active_windows : nan;
  score.fraction_estimated =
      score.active_windows ? static_cast<double>(score.estimated_windows) / score.active_windows
                           : 0.0;
  return score;
}

void CheckCutoff(double cutoff_m, const std::string& option) {
  if (std::isfinite(cutoff_m) && cutoff_m > 0) return;
  std::ostringstream text;
  text << option << " = " << cutoff_m << ": must be a finite distance above 0 m";
  throw InputError(text.str());
}

double Improvement(double error_ra, double error_da) { return error_ra / error_da - 1.0; }

}  // namespace diffloc
