// The reflectors of the image-source method (sim/planar_polygons.cpp, DESIGN §6.1): a shoebox is
// six polygons whose planes face into the air, and containment is judged in the plane.
#include "core/planar_polygons.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

TEST(PlanarPolygons, AShoeboxIsSixInwardFacingWalls) {
  const Mesh mesh = BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)});
  const std::vector<PlanarPolygon> walls = MergeCoplanarTriangles(mesh);
  ASSERT_EQ(walls.size(), 6u);
  double area = 0;
  std::size_t triangles = 0;
  const Vec3 centre(3, 2.5, 1.5);
  for (const PlanarPolygon& w : walls) {
    area += w.area;
    triangles += w.triangles.size();
    EXPECT_GT(w.SignedDistance(centre), 0.0);  // the normal points into the air
    EXPECT_NEAR(w.normal.norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(area, 2 * (6 * 5 + 6 * 3 + 5 * 3), 1e-9);
  EXPECT_EQ(triangles, mesh.NumTriangles());
}

TEST(PlanarPolygons, ContainmentAndTheMinimumArea) {
  const Mesh mesh = BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)});
  const std::vector<PlanarPolygon> walls = MergeCoplanarTriangles(mesh);
  const PlanarPolygon* floor = nullptr;
  for (const PlanarPolygon& w : walls)
    if (w.normal.z() > 0.99) floor = &w;
  ASSERT_NE(floor, nullptr);
  EXPECT_NEAR(floor->offset, 0.0, 1e-12);
  EXPECT_TRUE(PolygonContains(mesh, *floor, Vec3(1, 1, 0)));
  EXPECT_FALSE(PolygonContains(mesh, *floor, Vec3(7, 1, 0)));
  EXPECT_TRUE(PolygonContains(mesh, *floor, Vec3(6.05, 1, 0), 0.1));
  PlanarPolygonOptions large;
  large.min_area_m2 = 20;  // only the 30 m² floor and ceiling remain
  EXPECT_EQ(MergeCoplanarTriangles(mesh, large).size(), 2u);
}

}  // namespace
}  // namespace diffloc
