#include "scenarios/simulation.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/mesh_export.h"
#include "core/ray_caster.h"
#include "sim/wav_source.h"

namespace diffloc {

RobotPose RobotPoseAt(const Scenario& scenario, double t) {
  RobotPose pose;
  pose.t = t;
  pose.position = scenario.robot.track.At(t);
  if (!scenario.robot.track.IsStatic()) {
    const Vec3 h = scenario.robot.track.Heading(t);
    pose.orientation = Eigen::AngleAxisd(std::atan2(h.y(), h.x()), Vec3::UnitZ());
  }
  return pose;
}

SimulationResult Simulate(const Scenario& scenario, const Mesh& true_mesh) {
  ValidateScenarioGeometry(scenario, true_mesh);
  SignalClass signal;
  std::optional<Activity> activity;
  if (scenario.source.signal == "wav") {
    const WavAnalysis wav = AnalyzeWav(scenario.source.wav);
    signal = {"wav", wav.profile_db, 0.0};
    activity.emplace(wav.active, wav.duration_s, scenario.duration_s);
  } else {
    if (!FindSignalClass(scenario.source.signal, &signal))
      throw InputError(scenario.file.string() + ": source.signal: unknown signal class");
    activity.emplace(scenario.source.signal, scenario.duration_s, scenario.source.activity,
                     scenario.seed);
  }
  if (scenario.source.level_db) signal.level_db = *scenario.source.level_db;
  const PathFinder finder(true_mesh, scenario.MakePathOptions());
  const GeometricFrontEnd front_end(scenario.geometric, signal);
  std::mt19937_64 rng(scenario.seed);

  SimulationResult result;
  const double hop = scenario.geometric.hop_s;
  const long long hops = static_cast<long long>(std::floor(scenario.duration_s / hop));
  const bool moving = !scenario.source.track.IsStatic() || !scenario.robot.track.IsStatic();
  std::vector<PropagationPath> paths;
  double paths_time = -1e9;
  bool have_paths = false;
  for (long long h = 0; h < hops; ++h) {
    const double t = h * hop;
    const bool active = activity->Active(t);
    const Vec3 source = scenario.source.track.At(t);
    const RobotPose pose = RobotPoseAt(scenario, t);
    if (active &&
        (!have_paths || (moving && t - paths_time >= scenario.simulation.path_update_s))) {
      paths = finder.Find(source, pose.position);
      paths_time = t;
      have_paths = true;
      ++result.path_computations;
      result.paths_last = paths.size();
    }
    OdasFrame frame;
    frame.time_stamp = h;
    frame.sources = front_end.Hop(paths, active, pose.orientation.inverse(), rng);
    result.frames.push_back(std::move(frame));
    result.truth.push_back({t, source, active, false});
  }
  // Line of sight, sampled every 0.1 s and held (it changes slowly).
  const RayCaster caster(true_mesh);
  bool los = false;
  double los_time = -1e9;
  for (TruthSample& s : result.truth) {
    if (s.t - los_time >= 0.1 - 1e-12) {
      los = !caster.Occluded(s.source, RobotPoseAt(scenario, s.t).position);
      los_time = s.t;
    }
    s.los = los;
  }
  for (double t = 0; t <= scenario.duration_s + 1e-9; t += 0.1)
    result.poses.push_back(RobotPoseAt(scenario, t));
  return result;
}

void WriteSimulation(const SimulationResult& result, const Scenario& scenario,
                     const Mesh& localizer_mesh, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create folder: " + ec.message());
  WriteFileAtomically(dir / "observations.json",
                      WriteOdasSsl(result.frames, scenario.geometric.max_directions));
  std::string poses =
      "# diffloc robot (array) poses, TUM RGB-D format: timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (const RobotPose& p : result.poses) {
    const Eigen::Quaterniond& q = p.orientation;
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.t,
                  p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w());
    poses += line;
  }
  WriteFileAtomically(dir / "poses.txt", poses);
  std::string truth = "t,x,y,z,active,los\n";
  for (const TruthSample& s : result.truth) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%d,%d\n", s.t, s.source.x(), s.source.y(),
                  s.source.z(), s.active ? 1 : 0, s.los ? 1 : 0);
    truth += line;
  }
  WriteFileAtomically(dir / "truth.csv", truth);
  ExportMesh(localizer_mesh, dir / "localizer_mesh.ply");
  WriteFileAtomically(dir / "scenario.yaml", ScenarioToYaml(scenario));
}

}  // namespace diffloc
