#include "core/trajectory.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"

namespace diffloc {

Trajectory Trajectory::Fixed(const Pose& pose) {
  Trajectory t({TimedPose{0.0, pose}});
  t.fixed_ = true;
  return t;
}

Trajectory::Trajectory(std::vector<TimedPose> poses) : poses_(std::move(poses)) {
  if (poses_.empty()) throw InputError("a trajectory needs at least one pose");
  for (std::size_t i = 1; i < poses_.size(); ++i)
    if (!(poses_[i].t > poses_[i - 1].t)) throw InputError("trajectory times must increase");
  fixed_ = poses_.size() == 1;
}

void Trajectory::Append(const TimedPose& pose) {
  if (!(pose.t > poses_.back().t)) {
    std::ostringstream msg;
    msg << "a pose at " << pose.t << " s after one at " << poses_.back().t
        << " s: pose times must increase";
    throw InputError(msg.str());
  }
  poses_.push_back(pose);
  fixed_ = false;
}

double Trajectory::Begin() const { return fixed_ ? -INFINITY : poses_.front().t; }
double Trajectory::End() const { return fixed_ ? INFINITY : poses_.back().t; }

bool Trajectory::Covers(double t0, double t1, double slack) const {
  return fixed_ || (t0 >= poses_.front().t - slack && t1 <= poses_.back().t + slack);
}

Pose Trajectory::At(double t, double slack) const {
  if (fixed_) return poses_.front().pose;
  if (!Covers(t, t, slack)) {
    std::ostringstream msg;
    msg << "no pose for t = " << t << " s: the trajectory covers " << poses_.front().t << " .. "
        << poses_.back().t << " s";
    throw InputError(msg.str());
  }
  if (t <= poses_.front().t) return poses_.front().pose;
  if (t >= poses_.back().t) return poses_.back().pose;
  auto it = std::upper_bound(poses_.begin(), poses_.end(), t,
                             [](double x, const TimedPose& p) { return x < p.t; });
  const TimedPose& b = *it;
  const TimedPose& a = *(it - 1);
  const double s = (t - a.t) / (b.t - a.t);
  Pose out;
  out.position = (1 - s) * a.pose.position + s * b.pose.position;
  out.orientation = a.pose.orientation.slerp(s, b.pose.orientation);
  return out;
}

std::optional<TimedPose> ParseTumLine(const std::string& line, const std::string& where,
                                      bool* normalised) {
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return std::nullopt;
  std::istringstream words(line);
  std::vector<double> v;
  std::string word;
  while (words >> word) {
    try {
      std::size_t used = 0;
      const double x = std::stod(word, &used);
      if (used != word.size()) throw std::invalid_argument(word);
      v.push_back(x);
    } catch (const std::exception&) {
      throw InputError(where + "'" + word + "' is not a number");
    }
  }
  if (v.size() != 8)
    throw InputError(where + "expected 8 numbers (timestamp tx ty tz qx qy qz qw), found " +
                     std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw InputError(where + "non-finite number");
  Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
  const double norm = q.norm();
  if (norm < 1e-9) throw InputError(where + "zero quaternion");
  if (normalised) *normalised = std::abs(norm - 1.0) > 1e-6;
  q.normalize();
  return TimedPose{v[0], {Vec3(v[1], v[2], v[3]), q}};
}

Trajectory ReadTumTrajectory(const std::filesystem::path& path, TumReadSummary* summary) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string() + ": no such file");
  std::ifstream in(path);
  std::string line;
  int number = 0;
  std::vector<TimedPose> poses;
  TumReadSummary local;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    bool normalised = false;
    const std::optional<TimedPose> pose = ParseTumLine(line, where, &normalised);
    if (!pose) continue;
    local.normalised_quaternions += normalised;
    if (!poses.empty() && !(pose->t > poses.back().t)) {
      std::ostringstream msg;
      msg << where << "timestamp " << pose->t << " does not increase (the previous is "
          << poses.back().t << ")";
      throw InputError(msg.str());
    }
    poses.push_back(*pose);
  }
  if (poses.empty()) throw InputError(path.string() + ": no poses");
  local.poses = poses.size();
  if (summary) *summary = local;
  Trajectory trajectory(std::move(poses));
  return trajectory;
}

Pose ParsePose(const std::string& text, const std::string& what) {
  std::vector<double> v;
  for (const std::string& part : SplitFields(text)) v.push_back(CsvNumber(part, "", what));
  if (v.size() != 3 && v.size() != 7)
    throw InputError(what + ": expected x,y,z or x,y,z,qx,qy,qz,qw");
  Pose pose;
  pose.position = Vec3(v[0], v[1], v[2]);
  if (v.size() == 7) {
    pose.orientation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
    if (pose.orientation.norm() < 1e-9) throw InputError(what + ": zero quaternion");
    pose.orientation.normalize();
  }
  return pose;
}

}  // namespace diffloc
