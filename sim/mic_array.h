// diffloc: the microphone array of the signal-level front end (DESIGN §6.4).
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// Microphone positions in the array's frame (metres, relative to the array's centre, which is
// the robot pose's position).
struct MicArray {
  std::vector<Vec3> positions;

  // The 8 corners of a cube of side `side_m` centred on the origin, like the cube arrays of the
  // paper and of RA-SSL (default 0.3 m).
  static MicArray Cube(double side_m = 0.3);

  int size() const { return static_cast<int>(positions.size()); }
  // Largest distance between two microphones (the aperture).
  double Aperture() const;
  // At least 2 microphones, finite, pairwise at least 1 cm apart.
  bool IsValid(std::string* error) const;
};

}  // namespace diffloc
