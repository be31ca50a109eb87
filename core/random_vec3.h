// diffloc: three draws of one distribution as a vector, in a fixed order.
//
// `Vec3(d(rng), d(rng), d(rng))` leaves the order of the draws to the compiler (a constructor's
// arguments are evaluated in an unspecified order): GCC draws z first, clang x first, so one seed
// gave two meshes, two particle clouds and two sets of results. DrawVec3 fixes the order as GCC's
// (z, then y, then x), the order every result before it was drawn in, so those stay as they were.
#pragma once

#include "core/mesh.h"

namespace diffloc {

// (x, y, z) with each component an independent draw of `distribution` from `rng`, drawn z first.
template <class Distribution, class Rng>
Vec3 DrawVec3(Distribution& distribution, Rng& rng) {
  const double z = distribution(rng);
  const double y = distribution(rng);
  const double x = distribution(rng);
  return Vec3(x, y, z);
}

}  // namespace diffloc
