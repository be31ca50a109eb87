// diffloc: is a point in the air of a mesh? (DESIGN §5.2)
#pragma once

#include "core/ray_caster.h"

namespace diffloc {

// A point is in free space when the first surfaces that rays from it meet face it: a back face
// means it is inside a solid. Six fixed axis directions vote; rays that escape (a hole in a
// scan) do not vote, and the point is in the air when the facing hits outnumber the others.
bool InFreeSpace(const RayCaster& caster, const Vec3& p);

}  // namespace diffloc
