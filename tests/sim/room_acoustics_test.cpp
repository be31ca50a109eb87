// Room acoustics: a shoebox's volume, surface and Eyring decay time.
#include "sim/room_acoustics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/materials.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

TEST(RoomAcoustics, ShoeboxVolumeSurfaceAndEyring) {
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  room.floor_material = room.wall_material = room.ceiling_material = "plaster";
  const RoomAcoustics r = ComputeRoomAcoustics(BuildRoomMesh(room), 343.0);
  EXPECT_NEAR(r.volume_m3, 90.0, 1e-9);
  EXPECT_NEAR(r.surface_m2, 126.0, 1e-9);
  EXPECT_FALSE(r.volume_from_bounds);
  const Material* plaster = FindMaterial("plaster");
  for (int b = 0; b < kNumBands; ++b) {
    EXPECT_NEAR(r.mean_absorption[b], plaster->absorption[b], 1e-12);
    EXPECT_NEAR(r.t60_s[b], 0.161 * 90 / (-126 * std::log(1 - plaster->absorption[b])),
                0.002 * r.t60_s[b]);
  }
  // An obstacle takes its volume from the air and adds its faces.
  room.obstacles.push_back({{3, 2.5}, {1, 1, 1}, "plaster"});
  const RoomAcoustics with = ComputeRoomAcoustics(BuildRoomMesh(room), 343.0);
  EXPECT_NEAR(with.volume_m3, 89.0, 1e-9);
  EXPECT_NEAR(with.surface_m2, 126.0 + 4.0, 1e-9);  // 4 sides + top − the floor under it
}

}  // namespace
}  // namespace diffloc
