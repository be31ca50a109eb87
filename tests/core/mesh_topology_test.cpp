// Edge adjacency (core/mesh_topology.cpp) of meshes whose edges can be counted by hand: a closed
// tetrahedron, the same with a face missing, a fin on one edge, and two separate pieces.
#include "core/mesh_topology.h"

#include <gtest/gtest.h>

namespace diffloc {
namespace {

Mesh Tetrahedron(const Vec3& at = Vec3::Zero()) {
  Mesh mesh;
  mesh.vertices = {at, at + Vec3(1, 0, 0), at + Vec3(0, 1, 0), at + Vec3(0, 0, 1)};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  mesh.ComputeNormals();
  mesh.material.assign(4, 0);
  mesh.material_names = {"plaster"};
  return mesh;
}

TEST(MeshTopology, ClosedOpenAndNonManifoldEdgesOfATetrahedron) {
  const MeshTopology closed = BuildTopology(Tetrahedron());
  EXPECT_EQ(closed.edges.size(), 6u);
  EXPECT_TRUE(closed.IsClosed());
  EXPECT_EQ(closed.num_components, 1);
  EXPECT_TRUE(closed.component_closed[0]);
  for (const MeshEdge& e : closed.edges) {
    EXPECT_LT(e.v0, e.v1);
    EXPECT_TRUE(e.IsManifold());
  }

  Mesh open = Tetrahedron();
  open.triangles.pop_back(), open.normals.pop_back(), open.material.pop_back();
  const MeshTopology o = BuildTopology(open);
  EXPECT_EQ(o.edges.size(), 6u);
  EXPECT_EQ(o.num_boundary_edges, 3u);  // the missing face's three edges
  EXPECT_FALSE(o.IsClosed());
  EXPECT_FALSE(o.component_closed[0]);

  Mesh fin = Tetrahedron();
  fin.vertices.push_back(Vec3(0.5, -1, 0));
  fin.triangles.push_back({0, 1, 4});  // a third triangle on edge 0–1
  fin.ComputeNormals();
  fin.material.push_back(0);
  const MeshTopology f = BuildTopology(fin);
  EXPECT_EQ(f.num_non_manifold_edges, 1u);
  EXPECT_EQ(f.num_boundary_edges, 2u);  // the fin's free edges
  EXPECT_FALSE(f.IsClosed());
}

TEST(MeshTopology, SeparatePiecesAreSeparateComponents) {
  Mesh two = Tetrahedron();
  two.Append(Tetrahedron(Vec3(5, 0, 0)));
  const MeshTopology t = BuildTopology(two);
  EXPECT_EQ(t.num_components, 2);
  EXPECT_TRUE(t.IsClosed());
  ASSERT_EQ(t.component.size(), 8u);
  EXPECT_EQ(t.component[0], t.component[3]);
  EXPECT_NE(t.component[0], t.component[4]);
}

}  // namespace
}  // namespace diffloc
