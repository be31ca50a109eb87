#include "sim/track.h"
#include "core/error.h"

#include <cmath>

namespace diffloc {

double Track::Length() const {
  double length = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    length += (waypoints[i] - waypoints[i - 1]).norm();
  return length;
}

double Track::Duration() const { return IsStatic() ? 0.0 : Length() / speed_mps; }

Vec3 Track::At(double t) const {
  if (IsStatic() || t <= 0) return waypoints.front();
  double remaining = t * speed_mps;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double leg = (waypoints[i] - waypoints[i - 1]).norm();
    if (remaining <= leg && leg > 0)
      return waypoints[i - 1] + (waypoints[i] - waypoints[i - 1]) * (remaining / leg);
    remaining -= leg;
  }
  return waypoints.back();
}

Vec3 Track::Heading(double t) const {
  if (IsStatic()) return Vec3::UnitX();
  double remaining = std::max(0.0, t) * speed_mps;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double leg = (waypoints[i] - waypoints[i - 1]).norm();
    if (remaining <= leg && leg > 0) return (waypoints[i] - waypoints[i - 1]) / leg;
    remaining -= leg;
  }
  return Vec3::UnitX();
}

bool Track::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) { return InvalidBecause(error, why); };
  if (waypoints.empty()) return fail("a track needs at least one point");
  for (const Vec3& p : waypoints)
    if (!p.allFinite()) return fail("track points must be finite");
  if (!std::isfinite(speed_mps) || speed_mps < 0)
    return fail("speed must be a non-negative number");
  if (!IsStatic() && !(speed_mps > 0)) return fail("a track with waypoints needs a positive speed");
  return true;
}

}  // namespace diffloc
