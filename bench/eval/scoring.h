// diffloc: scoring estimates against the truth (DESIGN §8).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/localizer.h"
#include "scenarios/simulation.h"

namespace diffloc {

// The cut-off c of the cut-off error (DESIGN §8): an estimate further off than c, and a window
// with sound but no estimate, each count c.
inline constexpr double kDefaultCutoffM = 2.0;

struct Score {
  int windows = 0;            // windows scored
  int active_windows = 0;     // windows in which the source sounded
  int estimated_windows = 0;  // active windows with an estimate
  int nlos_windows = 0;       // active windows out of line of sight
  int nlos_estimated = 0;
  double mean_l2_m = 0;       // mean L2 error over active windows with an estimate (NaN if none)
  double mean_l2_nlos_m = 0;  // the same over NLOS windows
  double fraction_estimated = 0;  // estimated / active
  // The cut-off error (DESIGN §8; OSPA of order 1 for one target): the mean over active windows
  // of min(‖x̂ − x‖, c), where a window without an estimate counts c. NaN when no window is
  // active. It cannot reward silence: a method that reports nothing scores exactly c.
  double cutoff_m = kDefaultCutoffM;  // c
  double cutoff_error_m = 0;

  // With several true sources (issue 28) cutoff_error_m is the mean over active windows of the
  // window's OSPA (order 1, cut-off c) between the estimates and the active true sources; a
  // window is active when any source sounds in it, and its errors (mean_l2_*) are those of the
  // assigned pairs. Per source, after the optimal assignment of each window: the mean over the
  // windows in which it sounds of min(‖x̂ − x‖, c), c where no estimate was assigned to it.
  struct PerSource {
    int active_windows = 0;
    int assigned_windows = 0;
    double cutoff_error_m = 0;  // NaN when it never sounds
  };
  std::vector<PerSource> per_source;  // one per true source (one entry for a lone source)
};

// The truth sample nearest to time t (`truth` one source's samples sorted by time, not empty).
const TruthSample& NearestTruth(const std::vector<TruthSample>& truth, double t);

// A window (centre t, length W) is active when any truth sample in it is active, and out of
// line of sight when most of its active samples are. The error of an estimate is its L2
// distance to the true source at the window's centre (nearest truth sample). `cutoff_m` > 0 is
// the cut-off error's c. Estimates with equal t are one window's set (one per window today).

Score ScoreEstimates(const std::vector<WindowEstimate>& estimates,
                     const std::vector<TruthSample>& truth, double window_s,
                     double cutoff_m = kDefaultCutoffM);

// Checks a cut-off given on the command line: InputError naming `option` unless finite and > 0.
void CheckCutoff(double cutoff_m, const std::string& option = "--cutoff-m");

// The improvement of DA-SSL over RA-SSL as the paper defines it: e_RA / e_DA − 1.
double Improvement(double error_ra, double error_da);

// The files `score` reads have their readers beside their writers: ReadEstimatesCsv in
// core/localizer.h, ReadTruthCsv in scenarios/simulation.h.

}  // namespace diffloc
