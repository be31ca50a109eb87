// diffloc: scoring estimates against the truth (DESIGN §8).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/localizer.h"
#include "scenarios/simulation.h"

namespace diffloc {

struct Score {
  int windows = 0;            // windows scored
  int active_windows = 0;     // windows in which the source sounded
  int estimated_windows = 0;  // active windows with an estimate
  int nlos_windows = 0;       // active windows out of line of sight
  int nlos_estimated = 0;
  double mean_l2_m = 0;       // mean L2 error over active windows with an estimate (NaN if none)
  double mean_l2_nlos_m = 0;  // the same over NLOS windows
  double fraction_estimated = 0;  // estimated / active
};

// A window (centre t, length W) is active when any truth sample in it is active, and out of
// line of sight when most of its active samples are. The error of an estimate is its L2
// distance to the true source at the window's centre (nearest truth sample).
Score ScoreEstimates(const std::vector<WindowEstimate>& estimates,
                     const std::vector<TruthSample>& truth, double window_s);

// The improvement of DA-SSL over RA-SSL as the paper defines it: e_RA / e_DA − 1.
double Improvement(double error_ra, double error_da);

// The files `score` reads have their readers beside their writers: ReadEstimatesCsv in
// core/localizer.h, ReadTruthCsv in scenarios/simulation.h.

}  // namespace diffloc
