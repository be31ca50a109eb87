#include "core/free_space.h"

namespace diffloc {

bool InFreeSpace(const RayCaster& caster, const Vec3& p) {
  if (!p.allFinite()) return false;
  int facing = 0, behind = 0;
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1),
                        Vec3(0, 0, -1)}) {
    if (const auto hit = caster.ClosestHit({p, d})) (hit->normal.dot(d) < 0 ? facing : behind)++;
  }
  return facing > behind;
}

}  // namespace diffloc
