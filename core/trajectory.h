// diffloc: robot (array) poses over time — TUM RGB-D trajectories or a fixed pose (DESIGN §5.3).
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

struct Pose {
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // array → world
};

struct TimedPose {
  double t = 0;
  Pose pose;
};

// Poses interpolated in time: linear in position, slerp in rotation. A one-pose trajectory is a
// fixed pose for all time.
class Trajectory {
 public:
  static Trajectory Fixed(const Pose& pose);
  explicit Trajectory(std::vector<TimedPose> poses);  // strictly increasing times

  // One more pose, later than the last (a stream of poses). Throws InputError, adding nothing,
  // when its time does not increase. A trajectory of two or more poses is no longer fixed.
  void Append(const TimedPose& pose);

  // The pose at t. Throws InputError when t lies outside the covered interval (by more than
  // `slack` seconds) of a timed trajectory.
  Pose At(double t, double slack = 1e-6) const;
  bool Covers(double t0, double t1, double slack = 1e-6) const;
  double Begin() const;
  double End() const;
  bool IsFixed() const { return fixed_; }
  const std::vector<TimedPose>& poses() const { return poses_; }

 private:
  std::vector<TimedPose> poses_;
  bool fixed_ = false;
};

struct TumReadSummary {
  std::size_t poses = 0;
  std::size_t normalised_quaternions = 0;  // non-unit quaternions that were normalised
};

// One line of a TUM trajectory: nullopt for a blank or '#' comment line, else the pose, its
// quaternion normalised (*normalised tells whether it had to be). Throws InputError `where` + what
// is wrong for a line that is not 8 finite numbers or has a zero quaternion.
std::optional<TimedPose> ParseTumLine(const std::string& line, const std::string& where,
                                      bool* normalised = nullptr);

// Reads `timestamp tx ty tz qx qy qz qw` lines ('#' comments, blank lines allowed). Throws
// InputError "FILE:LINE: …" for a malformed line, a non-finite number, a zero quaternion or a
// time that does not increase. Non-unit quaternions are normalised and counted in *summary.
Trajectory ReadTumTrajectory(const std::filesystem::path& path, TumReadSummary* summary = nullptr);

// Parses "x,y,z" or "x,y,z,qx,qy,qz,qw" (a fixed pose). Throws InputError naming `what`.
Pose ParsePose(const std::string& text, const std::string& what);

}  // namespace diffloc
