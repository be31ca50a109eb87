// Is a point in the air? (core/free_space.cpp): inside the room, inside the obstacle, outside
// the room, and in an open scan whose rays escape.
#include "core/free_space.h"

#include <gtest/gtest.h>

#include "core/ray_caster.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

TEST(FreeSpace, AirOfThePaperRoomButNotTheBoxOrOutside) {
  const RayCaster caster(BuildRoomMesh(PaperRoom()));  // box: x 2.7–4.3, y 3.1–3.9, z 0–2
  EXPECT_TRUE(InFreeSpace(caster, Vec3(1, 1, 1.5)));
  EXPECT_TRUE(InFreeSpace(caster, Vec3(3.5, 3.5, 2.5)));   // over the box
  EXPECT_FALSE(InFreeSpace(caster, Vec3(3.5, 3.5, 1.0)));  // inside it
  EXPECT_FALSE(InFreeSpace(caster, Vec3(-1, 3, 1.5)));     // outside the room
}

// The paper room without its ceiling, as a scan that missed it: the upward ray escapes and the
// other five decide.
TEST(FreeSpace, EscapingRaysDoNotVote) {
  const Mesh room = BuildRoomMesh(PaperRoom());
  Mesh mesh = room;
  mesh.triangles.clear(), mesh.normals.clear(), mesh.material.clear();
  for (std::size_t t = 0; t < room.NumTriangles(); ++t) {
    if (room.Centroid(t).z() > 2.999) continue;  // the ceiling (z = 3)
    mesh.triangles.push_back(room.triangles[t]);
    mesh.normals.push_back(room.normals[t]);
    mesh.material.push_back(room.material[t]);
  }
  ASSERT_LT(mesh.NumTriangles(), room.NumTriangles());
  const RayCaster caster(mesh);
  EXPECT_TRUE(InFreeSpace(caster, Vec3(1, 1, 1.5)));
  EXPECT_FALSE(InFreeSpace(caster, Vec3(3.5, 3.5, 1.0)));
}

}  // namespace
}  // namespace diffloc
