#include "core/normal_orientation.h"

#include <gtest/gtest.h>

#include <random>

#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

std::size_t CountDifferent(const Mesh& a, const Mesh& b) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < a.NumTriangles(); ++t) n += a.normals[t].dot(b.normals[t]) < 0.9;
  return n;
}

TEST(OrientNormals, BuiltRoomIsAlreadyIntoTheAir) {
  Mesh mesh = BuildRoomMesh(PaperRoom());
  const Mesh before = mesh;
  const NormalOrientationSummary s = OrientNormalsIntoAir(&mesh);
  EXPECT_EQ(s.flipped_triangles, 0u);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.closed_components, 1);
  EXPECT_EQ(CountDifferent(mesh, before), 0u);
}

TEST(OrientNormals, RepairsRandomFlipsAndAWhollyInvertedRoom) {
  const Mesh truth = BuildReconstructedRoomMesh(PaperRoom());
  std::mt19937 rng(5);
  for (bool invert_all : {false, true}) {
    Mesh mesh = truth;
    for (std::size_t t = 0; t < mesh.NumTriangles(); ++t)
      if (invert_all || rng() % 3 == 0) mesh.Flip(t);
    ASSERT_GT(CountDifferent(mesh, truth), 100u);
    OrientNormalsIntoAir(&mesh);
    EXPECT_EQ(CountDifferent(mesh, truth), 0u) << "invert_all=" << invert_all;
    // With an explicit interior point in the air, the same answer.
    Mesh again = truth;
    for (std::size_t t = 0; t < again.NumTriangles(); t += 2) again.Flip(t);
    OrientNormalsIntoAir(&again, {.interior_point = Vec3(1, 1, 1)});
    EXPECT_EQ(CountDifferent(again, truth), 0u);
  }
}

TEST(OrientNormals, SeparateObstacleFacesOutwardsShellInwards) {
  // Shell 4 x 4 x 3 and a floating cube [1, 2]^3, as two closed components, both wound outwards.
  BoxRoom shell;
  shell.size = Vec3(4, 4, 3);
  Mesh mesh = BuildRoomMesh(shell);  // inward
  BoxRoom cube_room;
  cube_room.size = Vec3(1, 1, 1);
  Mesh cube = BuildRoomMesh(cube_room);
  for (Vec3& v : cube.vertices) v += Vec3(1, 1, 1);
  mesh.Append(cube);  // its normals face into the cube: wrong for an obstacle
  const std::size_t shell_tris = mesh.NumTriangles() - cube.NumTriangles();
  for (std::size_t t = 0; t < shell_tris; ++t) mesh.Flip(t);  // shell now wrong too
  OrientNormalsIntoAir(&mesh, {.interior_point = Vec3(3, 3, 2)});
  const Vec3 centre(2, 2, 1.5), cube_centre(1.5, 1.5, 1.5);
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t) {
    const Vec3 c = mesh.Centroid(t);
    if (t < shell_tris) {
      EXPECT_GT(mesh.normals[t].dot(centre - c), 0) << "shell triangle " << t;
    } else {
      EXPECT_LT(mesh.normals[t].dot(cube_centre - c), 0) << "cube triangle " << t;
    }
  }
}

TEST(OrientNormals, OpenScanFacesTheInteriorPoint) {
  // A room without its ceiling is open; all normals should face the point in the air.
  Mesh mesh = BuildReconstructedRoomMesh(PaperRoom());
  Mesh open;
  open.vertices = mesh.vertices;
  open.material_names = mesh.material_names;
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t)
    if (mesh.Centroid(t).z() < 2.95) {
      open.triangles.push_back(mesh.triangles[t]);
      open.material.push_back(mesh.material[t]);
    }
  CleanMesh(&open, {.weld_tolerance_m = 0});
  const Mesh truth = open;
  for (std::size_t t = 0; t < open.NumTriangles(); ++t) open.Flip(t);
  OrientNormalsIntoAir(&open, {.interior_point = Vec3(1.0, 1.0, 1.5)});
  EXPECT_EQ(CountDifferent(open, truth), 0u);
}

}  // namespace
}  // namespace diffloc
