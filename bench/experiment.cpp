#include "bench/experiment.h"

#include <algorithm>
#include <chrono>

#include "core/mesh_loader.h"
#include "sim/odas_writer.h"

namespace diffloc {
Trajectory TrajectoryOf(const SimulationResult& simulation) {
  std::vector<TimedPose> poses;
  for (const RobotPose& p : simulation.poses) poses.push_back({p.t, {p.position, p.orientation}});
  return Trajectory(std::move(poses));
}

MethodRun Localize(const Mesh& mesh, const std::vector<OdasHop>& hops, const Trajectory& poses,
                   const std::vector<TruthSample>& truth, int N_d, const LocalizerOptions& base) {
  LocalizerOptions options = base;
  options.tracer.N_d = N_d;
  Localizer localizer(mesh, options);
  MethodRun run;
  run.method = N_d == 0 ? "RA-SSL" : "DA-SSL";
  run.N_d = N_d;
  run.estimates = localizer.Run(hops, poses);
  run.score = ScoreEstimates(run.estimates, truth, options.window_s);
  int heard = 0;
  for (const WindowEstimate& e : run.estimates) {
    if (!e.has_observations) continue;
    ++heard;
    run.mean_direct += e.counts.direct;
    run.mean_reflection += e.counts.reflection;
    run.mean_diffraction += e.counts.diffraction;
  }
  if (heard) {
    run.mean_direct /= heard;
    run.mean_reflection /= heard;
    run.mean_diffraction /= heard;
  }
  return run;
}

ExperimentResult RunExperiment(const Scenario& scenario, const std::vector<int>& N_d_values,
                               const LocalizerOptions& base) {
  ExperimentResult result;
  result.scenario = scenario.name;
  const auto start = std::chrono::steady_clock::now();
  const Mesh true_mesh = TrueMesh(scenario);
  result.simulation = Simulate(scenario, true_mesh);
  result.simulate_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The localizer gets exactly what a robot would: the ODAS text, the poses, its own mesh with
  // normals oriented from the robot's first position.
  OdasReadOptions odas;
  odas.hop_s = scenario.geometric.hop_s;
  const std::vector<OdasHop> hops =
      ParseOdasSsl(WriteOdasSsl(result.simulation.frames, scenario.geometric.max_directions),
                   scenario.name + "/observations.json", odas);
  Mesh mesh = LocalizerMesh(scenario);
  NormalOrientationOptions orientation;
  orientation.interior_point = result.simulation.poses.front().position;
  OrientNormalsIntoAir(&mesh, orientation);
  const Trajectory poses = TrajectoryOf(result.simulation);
  LocalizerOptions options = base;
  options.seed = scenario.seed;
  for (int N_d : N_d_values)
    result.runs.push_back(Localize(mesh, hops, poses, result.simulation.truth, N_d, options));
  return result;
}

}  // namespace diffloc
