// diffloc: one scenario end to end — simulate, localize with each method, score (DESIGN §8).
//
// A scenario's seed-independent parts (its true mesh, the localizer's mesh with normals oriented
// from the robot's first pose) are prepared once; each seed is then one draw of everything
// random — clap timing, waveform, tails, sensor and front-end noise, the particle filter — from
// that one 64-bit value (core/seed.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/eval/scoring.h"
#include "core/localizer.h"
#include "core/odas_reader.h"
#include "scenarios/localizer_preset.h"
#include "scenarios/scenario.h"

namespace diffloc {

// One localizer configuration: a name for the tables, the preset it started from, its options.
struct Method {
  std::string name;          // "RA-SSL" (N_d = 0) or "DA-SSL" (N_d > 0)
  std::string preset;        // "paper" or "diffloc" (or "custom")
  LocalizerOptions options;  // options.seed is replaced by the run's filter stream
  double energy_threshold = OdasReadOptions{}.energy_threshold;  // the reader's E threshold
  // The localizer takes the scenario's speed of sound (from its temperature, as a user measures
  // it in their room) unless the method's parameters name `speed_of_sound` themselves.
  bool scene_speed_of_sound = true;
};

// RA-SSL (N_d = 0) and DA-SSL (N_d) from `base`, named by the method. RA-SSL knows no diffraction:
// its forward predictions (forward and hybrid likelihoods) take forward.max_diffractions = 0.
Method MakeMethod(const std::string& preset, const LocalizerOptions& base, int N_d);

struct MethodRun {
  std::string method;  // Method::name
  std::string preset;
  int N_d = 0;
  Score score;
  std::vector<WindowEstimate> estimates;
  double mean_direct = 0, mean_reflection = 0, mean_diffraction = 0;  // rays per window with sound
  long long rays_cut = 0;  // rays refused by the per-window cap, over the run
  // Medians over the windows with sound of the measured trace and filter times (ms). Timings,
  // not results: they change from run to run.
  double trace_ms_median = 0, filter_ms_median = 0;
  // Under the forward or hybrid likelihood, per active window with an estimate: the forward
  // log-likelihood of the true source minus that of the estimate (DESIGN §5.6). Positive: the
  // model prefers the truth and the filter did not find it (a search failure); negative: the
  // model prefers the estimate (a model failure). Empty without the forward model.
  std::vector<double> forward_gaps;
};

// What every seed of a scenario shares.
struct PreparedScenario {
  Scenario scenario;
  Mesh true_mesh;
  Mesh localizer_mesh;  // normals oriented into the air from the robot's first position
};

// Builds both meshes (the geometry is validated when a seed is simulated). Throws InputError.
PreparedScenario PrepareScenario(const Scenario& scenario);

struct ExperimentResult {
  std::string scenario;
  std::uint64_t seed = 0;
  SimulationResult simulation;  // the audio is dropped unless asked for
  std::vector<MethodRun> runs;
  double simulate_s = 0;
};

// One seed: simulates the scenario with `seed`, writes the ODAS stream and reads it back through
// the reader a real robot's output would go through, and localizes it with every method (the
// filter seeded from the seed's filter stream, with the scenario's speed of sound unless the
// method names its own); each run is scored with the cut-off `cutoff_m`.
// In a scenario with several sources the diffloc preset's methods track up to that many
// (tracks.max_sources; under the forward likelihoods each track scores its own arrivals); the
// paper preset's stay one filter.
ExperimentResult RunSeed(const PreparedScenario& prepared, std::uint64_t seed,
                         const std::vector<Method>& methods, bool keep_audio = false,
                         double cutoff_m = kDefaultCutoffM);

// The scenario's own seed, with the default preset's RA-SSL/DA-SSL for each N_d (kept for the
// tests and the simplest callers).
ExperimentResult RunExperiment(const Scenario& scenario, const std::vector<int>& N_d_values,
                               const LocalizerOptions& base);

// Localizes `hops` with `options` and scores against `truth` with the cut-off `cutoff_m`.
MethodRun Localize(const Mesh& mesh, const std::vector<OdasHop>& hops, const Trajectory& poses,
                   const std::vector<TruthSample>& truth, const LocalizerOptions& options,
                   double cutoff_m = kDefaultCutoffM);

Trajectory TrajectoryOf(const SimulationResult& simulation);

}  // namespace diffloc
