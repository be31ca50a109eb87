// diffloc: the triangle mesh that both the simulator and the localizer work on (DESIGN §4).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace diffloc {

using Vec3 = Eigen::Vector3d;
using Box3 = Eigen::AlignedBox3d;

// An indexed triangle mesh in the world frame (right-handed, z up, metres).
//
// Invariants once a mesh has gone through CleanMesh (every loader and builder does this):
// - every triangle has three distinct vertex indices and an area above the clean threshold;
// - `normals[t]` is the unit normal of triangle t, consistent with its winding
//   (counter-clockwise seen from the side the normal points to);
// - `material[t]` indexes `material_names` (which holds at least one name).
// After OrientNormalsIntoAir, the normals also point into the air (DESIGN §4).
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec3> normals;
  std::vector<int> material;
  std::vector<std::string> material_names;

  std::size_t NumTriangles() const { return triangles.size(); }
  bool Empty() const { return triangles.empty(); }

  // Axis-aligned bounds of the vertices that triangles use (empty box for an empty mesh).
  Box3 Bounds() const;
  double Area(std::size_t t) const;
  Vec3 Centroid(std::size_t t) const;
  const Vec3& Vertex(std::size_t t, int corner) const { return vertices[triangles[t][corner]]; }

  // Recomputes `normals` from the winding. Degenerate triangles get a zero normal.
  void ComputeNormals();
  // Reverses the winding (and the normal) of triangle t.
  void Flip(std::size_t t);
  // Appends `other` (vertices, triangles, normals, materials by name).
  void Append(const Mesh& other);
};

struct MeshCleanOptions {
  // Vertices closer than this are welded into one (DESIGN §4: 1 mm).
  double weld_tolerance_m = 1e-3;
  // Triangles with a smaller area are dropped as degenerate.
  double min_triangle_area_m2 = 1e-10;
};

struct MeshCleanSummary {
  std::size_t vertices_in = 0;
  std::size_t vertices_out = 0;
  std::size_t degenerate_triangles_dropped = 0;
};

// Welds vertices within the tolerance, drops degenerate and duplicate triangles (the same vertices
// in the same winding; the opposite winding is a two-sided surface and stays), removes unused
// vertices and recomputes the normals. Deterministic: the result depends only on the input.
MeshCleanSummary CleanMesh(Mesh* mesh, const MeshCleanOptions& options = {});

}  // namespace diffloc
