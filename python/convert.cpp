// diffloc's Python module: the converters bindings.h declares.
#include <cmath>

#include "core/error.h"
#include "python/bindings.h"

namespace diffloc::python {

Vec3 ToVec3(const py::handle& value, const std::string& what) {
  const auto a = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != 3)
    throw InputError(what + ": expected three numbers x, y, z (m)");
  const Vec3 v(a.at(0), a.at(1), a.at(2));
  if (!v.allFinite()) throw InputError(what + ": coordinates must be finite");
  return v;
}

py::array_t<double> NewMatrix(std::size_t rows, std::size_t cols, double** data) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  *data = out.mutable_data();
  std::fill(*data, *data + rows * cols, 0.0);
  return out;
}

py::array_t<double> PosesToArray(const std::vector<TimedPose>& poses) {
  double* d = nullptr;
  py::array_t<double> out = NewMatrix(poses.size(), 8, &d);
  for (const TimedPose& p : poses) {
    const Eigen::Quaterniond& q = p.pose.orientation;
    const double row[8] = {
        p.t,  p.pose.position.x(), p.pose.position.y(), p.pose.position.z(), q.x(), q.y(), q.z(),
        q.w()};
    d = std::copy(row, row + 8, d);
  }
  return out;
}

namespace {

Pose PoseOfRow(const double* r, bool has_orientation, const std::string& what) {
  Pose pose;
  pose.position = Vec3(r[0], r[1], r[2]);
  if (!pose.position.allFinite()) throw InputError(what + ": the position must be finite");
  if (has_orientation) {
    Eigen::Quaterniond q(r[6], r[3], r[4], r[5]);  // w, x, y, z
    const double norm = q.norm();
    if (!std::isfinite(norm) || norm < 1e-9)
      throw InputError(what + ": the quaternion must be finite and non-zero");
    pose.orientation = q.normalized();
  }
  return pose;
}

}  // namespace

Trajectory ToTrajectory(const py::handle& poses) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(poses);
  if (a && a.ndim() == 1 && (a.shape(0) == 3 || a.shape(0) == 7))
    return Trajectory::Fixed(PoseOfRow(a.data(), a.shape(0) == 7, "poses"));
  if (!a || a.ndim() != 2 || a.shape(1) != 8 || a.shape(0) == 0)
    throw InputError(
        "poses: expected rows t, x, y, z, qx, qy, qz, qw (N × 8, N ≥ 1) or one fixed pose "
        "x, y, z[, qx, qy, qz, qw]");
  std::vector<TimedPose> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const double* r = a.data(i, 0);
    const std::string what = "poses: row " + std::to_string(i);
    if (!std::isfinite(r[0])) throw InputError(what + ": the time must be finite");
    if (!out.empty() && !(r[0] > out.back().t))
      throw InputError(what + ": times must increase (" + std::to_string(r[0]) + " after " +
                       std::to_string(out.back().t) + ")");
    out.push_back({r[0], PoseOfRow(r + 1, true, what)});
  }
  return Trajectory(std::move(out));
}

}  // namespace diffloc::python
