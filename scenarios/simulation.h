// diffloc: running a scenario through the forward simulator — what the robot would record.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "scenarios/scenario.h"
#include "sim/odas_writer.h"

namespace diffloc {

struct RobotPose {
  double t = 0;
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // array → world
};

struct TruthSample {
  double t = 0;
  Vec3 source = Vec3::Zero();
  bool active = false;
  bool los = false;  // the direct path from source to array is unoccluded
};

struct SimulationResult {
  std::vector<OdasFrame> frames;   // one per hop, directions in the array's frame
  std::vector<RobotPose> poses;    // every 0.1 s
  std::vector<TruthSample> truth;  // one per hop
  std::size_t path_computations = 0;
  std::size_t paths_last = 0;  // paths found at the last computation
};

// The robot's pose at t: position from its track, yaw along its direction of travel.
RobotPose RobotPoseAt(const Scenario& scenario, double t);

// Simulates the whole scenario on its true mesh. Deterministic for the scenario's seed.
SimulationResult Simulate(const Scenario& scenario, const Mesh& true_mesh);

// Writes observations.json (ODAS SSL), poses.txt (TUM), truth.csv, localizer_mesh.ply and the
// resolved scenario.yaml into `dir` (created if needed); each file atomically.
void WriteSimulation(const SimulationResult& result, const Scenario& scenario,
                     const Mesh& localizer_mesh, const std::filesystem::path& dir);

}  // namespace diffloc
