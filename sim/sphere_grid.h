// diffloc: directions on the unit sphere from a subdivided icosahedron — the scan grid of
// SRP-PHAT (ODAS scans the same kind of grid).
#pragma once

#include <vector>

#include "core/mesh.h"

namespace diffloc {

struct SphereGrid {
  std::vector<Vec3> directions;              // unit vectors
  std::vector<std::vector<int>> neighbours;  // indices sharing a triangle edge with each point

  // The icosahedron's 12 vertices with every triangle split in four `level` times, projected on
  // the sphere: 10·4^level + 2 points (level 4: 2562, about 4° apart). level in [0, 6].
  static SphereGrid Icosahedral(int level);
};

}  // namespace diffloc
