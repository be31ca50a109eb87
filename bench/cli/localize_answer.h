// diffloc: what `localize` ends with — the estimate a person wants, or why there is none.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/localizer.h"
#include "core/odas_reader.h"
#include "core/trajectory.h"

namespace diffloc {

// The answer of a run. For a static array (a fixed pose, or poses within 0.1 m of each other):
// the component-wise median of the positions of the windows with an estimate, with the median
// distance of those positions from it (their spread). For a moving array: the last estimate and
// the length of the track the estimates draw.
struct LocalizeAnswer {
  bool static_array = true;
  // All windows, those with sound (observations), those of them with an estimate, and those
  // without sound that repeat an earlier estimate (LocalizerOptions::hold_s).
  int windows = 0, heard = 0, estimated = 0, held = 0;
  Vec3 position = Vec3::Zero();  // the median or the last estimate
  double spread_m = 0;           // static: median distance from `position`
  double last_t = 0;             // moving: the last estimate's time
  double track_m = 0;            // moving: the summed steps between estimates
  // The uncertainty: the median over the (not held) estimates of the cloud's largest standard
  // deviation (axis_m of estimates.csv, m); large where the windows give a bearing but little
  // range.
  double axis_m = 0;
  // One line on why nothing was estimated and what to try; with estimates, a caution (the
  // observations carry no delays, so out of line of sight the position is a bearing's guess), or
  // empty.
  std::string hint;
};

// `wedges`: how many wedges the localizer found on its mesh; `sigma_axis_m`: the convergence
// threshold of the `axis` test (the hint quotes it), 0 for the `det` test.
LocalizeAnswer SummarizeLocalization(const std::vector<WindowEstimate>& estimates,
                                     const std::vector<OdasHop>& hops, const Trajectory& poses,
                                     int N_d, std::size_t wedges, double sigma_axis_m);

// The answer as the closing lines of `localize` (each ends with a newline).
std::string AnswerText(const LocalizeAnswer& answer);

// The answer as one JSON object (`localize --json`).
nlohmann::ordered_json AnswerJson(const LocalizeAnswer& answer);

}  // namespace diffloc
