// diffloc: where a source or the robot is at time t (DESIGN §6.3).
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// A static point (one waypoint) or waypoints walked at a constant speed, piecewise linearly;
// after the last waypoint the track stays there.
struct Track {
  std::vector<Vec3> waypoints{Vec3::Zero()};
  double speed_mps = 0.0;  // must be > 0 when there are two or more waypoints

  bool IsStatic() const { return waypoints.size() < 2; }
  double Length() const;
  // Time to walk the whole track (0 for a static one).
  double Duration() const;
  Vec3 At(double t) const;
  // Unit direction of travel at t (x axis for a static track or after the end).
  Vec3 Heading(double t) const;

  bool IsValid(std::string* error) const;
};

}  // namespace diffloc
