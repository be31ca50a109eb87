#include "bench/eval/experiment.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "core/mesh_loader.h"
#include "core/seed.h"
#include "core/statistics.h"
#include "sim/odas_writer.h"

namespace diffloc {

Method MakeMethod(const std::string& preset, const LocalizerOptions& base, int N_d) {
  Method m{N_d == 0 ? "RA-SSL" : "DA-SSL", preset, base, OdasReadOptions{}.energy_threshold, true};
  m.options.tracer.N_d = N_d;
  // RA-SSL knows no diffraction: neither its rays nor its forward predictions bend (issue 23).
  if (N_d == 0) m.options.forward.max_diffractions = 0;
  return m;
}

Trajectory TrajectoryOf(const SimulationResult& simulation) { return Trajectory(simulation.poses); }

MethodRun Localize(const Mesh& mesh, const std::vector<OdasHop>& hops, const Trajectory& poses,
                   const std::vector<TruthSample>& truth, const LocalizerOptions& options,
                   double cutoff_m) {
  Localizer localizer(mesh, options);
  MethodRun run;
  run.method = options.tracer.N_d == 0 ? "RA-SSL" : "DA-SSL";
  run.N_d = options.tracer.N_d;
  run.estimates = localizer.Run(hops, poses, [&](const WindowEstimate& e) {
    const ForwardWindow* forward = localizer.last_forward();
    if (!forward || !e.converged || !e.has_observations || truth.empty()) return;
    const TruthSample& at = NearestTruth(truth, e.t);
    if (at.active)
      run.forward_gaps.push_back(forward->LogLikelihood(at.source) -
                                 forward->LogLikelihood(e.position));
  });
  run.score = ScoreEstimates(run.estimates, truth, options.window_s, cutoff_m);
  std::vector<double> trace_ms, filter_ms;
  for (const WindowEstimate& e : run.estimates) {
    if (!e.has_observations) continue;
    run.mean_direct += e.counts.direct;
    run.mean_reflection += e.counts.reflection;
    run.mean_diffraction += e.counts.diffraction;
    run.rays_cut += e.counts.cut;
    trace_ms.push_back(e.trace_ms);
    filter_ms.push_back(e.filter_ms);
  }
  if (const double heard = static_cast<double>(trace_ms.size()); heard > 0) {
    run.mean_direct /= heard;
    run.mean_reflection /= heard;
    run.mean_diffraction /= heard;
    run.trace_ms_median = SpreadOf(trace_ms).median;
    run.filter_ms_median = SpreadOf(filter_ms).median;
  }
  return run;
}

PreparedScenario PrepareScenario(const Scenario& scenario) {
  PreparedScenario p{scenario, TrueMesh(scenario), LocalizerMesh(scenario)};
  // The localizer gets what a robot would have: its own mesh, normals oriented from its first
  // position.
  NormalOrientationOptions orientation;
  orientation.interior_point = RobotPoseAt(scenario, 0.0).pose.position;
  OrientNormalsIntoAir(&p.localizer_mesh, orientation);
  return p;
}

ExperimentResult RunSeed(const PreparedScenario& prepared, std::uint64_t seed,
                         const std::vector<Method>& methods, bool keep_audio, double cutoff_m) {
  Scenario scenario = prepared.scenario;
  scenario.seed = seed;
  ExperimentResult result;
  result.scenario = scenario.name;
  result.seed = seed;
  const auto start = std::chrono::steady_clock::now();
  result.simulation = Simulate(scenario, prepared.true_mesh);
  result.simulate_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!keep_audio) Channels().swap(result.simulation.recording.audio);
  // The localizer reads the ODAS text, as it would a real robot's.
  const std::string text =
      WriteOdasSsl(result.simulation.observed.Frames(), scenario.frontend_common.max_directions);
  std::map<double, std::vector<OdasHop>> hops_by_threshold;
  const Trajectory poses = TrajectoryOf(result.simulation);
  for (const Method& method : methods) {
    std::vector<OdasHop>& hops = hops_by_threshold[method.energy_threshold];
    if (hops.empty()) {
      OdasReadOptions odas;
      odas.hop_s = scenario.frontend_common.hop_s;
      odas.energy_threshold = method.energy_threshold;
      hops = ParseOdasSsl(text, scenario.name + "/observations.json", odas);
    }
    LocalizerOptions options = method.options;
    options.seed = DeriveSeed(seed, SeedStream::kFilter);
    if (method.scene_speed_of_sound) options.filter.speed_of_sound = scenario.SpeedOfSound();
    // A scene with several sources: the diffloc preset tracks up to that many (as a user sets
    // max_sources for their room); the paper's method stays the one filter it published.
    const int sources = static_cast<int>(scenario.sources.size());
    if (method.preset == "diffloc")
      options.tracks.max_sources = std::max(options.tracks.max_sources, sources);
    MethodRun run =
        Localize(prepared.localizer_mesh, hops, poses, result.simulation.truth, options, cutoff_m);
    run.method = method.name;
    run.preset = method.preset;
    result.runs.push_back(std::move(run));
  }
  return result;
}

ExperimentResult RunExperiment(const Scenario& scenario, const std::vector<int>& N_d_values,
                               const LocalizerOptions& base) {
  std::vector<Method> methods;
  for (int N_d : N_d_values) methods.push_back(MakeMethod("diffloc", base, N_d));
  return RunSeed(PrepareScenario(scenario), scenario.seed, methods);
}

}  // namespace diffloc
