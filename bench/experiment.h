// diffloc: one scenario end to end — simulate, localize with each method, score.
#pragma once

#include <string>
#include <vector>

#include "bench/scoring.h"
#include "core/localizer.h"
#include "scenarios/scenario.h"

namespace diffloc {

struct MethodRun {
  std::string method;  // "RA-SSL" (N_d = 0) or "DA-SSL" (N_d > 0)
  int N_d = 0;
  Score score;
  std::vector<WindowEstimate> estimates;
  double mean_direct = 0, mean_reflection = 0, mean_diffraction = 0;  // rays per window
};

struct ExperimentResult {
  std::string scenario;
  SimulationResult simulation;
  std::vector<MethodRun> runs;
  double simulate_s = 0;
};

// Simulates `scenario` on its true mesh, writes the ODAS stream through the same reader a real
// robot's would go through, and localizes on the scenario's localizer mesh with each N_d.
ExperimentResult RunExperiment(const Scenario& scenario, const std::vector<int>& N_d_values,
                               const LocalizerOptions& base);

// Localizes `hops` with N_d and scores against `truth` (shared by RunExperiment and tests).
MethodRun Localize(const Mesh& mesh, const std::vector<OdasHop>& hops, const Trajectory& poses,
                   const std::vector<TruthSample>& truth, int N_d, const LocalizerOptions& base);

Trajectory TrajectoryOf(const SimulationResult& simulation);

}  // namespace diffloc
