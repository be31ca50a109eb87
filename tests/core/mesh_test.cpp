// Mesh cleaning: vertices welded within the tolerance, degenerate triangles dropped.
#include "core/mesh.h"

#include <gtest/gtest.h>

#include "core/mesh_topology.h"

namespace diffloc {
namespace {

TEST(CleanMesh, WeldsVerticesWithinToleranceAndDropsDegenerates) {
  Mesh mesh;
  // Two triangles of a unit square whose shared corners differ by 0.4 mm, plus a sliver.
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.0004, 0, 0}, {1, 1.0004, 0},
                   {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  const MeshCleanSummary s = CleanMesh(&mesh);
  EXPECT_EQ(mesh.NumTriangles(), 2u);
  EXPECT_EQ(s.degenerate_triangles_dropped, 1u);
  EXPECT_EQ(mesh.vertices.size(), 4u);  // the square's corners
  const MeshTopology topo = BuildTopology(mesh);
  EXPECT_EQ(topo.num_boundary_edges, 4u);
  EXPECT_EQ(topo.num_components, 1);
  for (const Vec3& n : mesh.normals) EXPECT_NEAR(n.z(), 1.0, 1e-6);
}

TEST(CleanMesh, KeepsVerticesFartherThanTolerance) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.002, 0, 0}, {1, 1.002, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  CleanMesh(&mesh);
  EXPECT_EQ(mesh.vertices.size(), 6u);
  EXPECT_EQ(BuildTopology(mesh).num_components, 2);
}

}  // namespace
}  // namespace diffloc
