#include "core/planar_polygons.h"

#include <cmath>
#include <map>

#include "core/mesh_topology.h"

namespace diffloc {

std::vector<PlanarPolygon> MergeCoplanarTriangles(const Mesh& mesh,
                                                  const PlanarPolygonOptions& options) {
  const MeshTopology topo = BuildTopology(mesh);
  std::vector<int> parent(mesh.NumTriangles());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const double cos_tol = std::cos(options.angle_tolerance_rad);
  for (const MeshEdge& e : topo.edges) {
    if (!e.IsManifold()) continue;
    const int a = e.triangles[0], b = e.triangles[1];
    const Vec3& na = mesh.normals[a];
    if (na.dot(mesh.normals[b]) < cos_tol) continue;
    if (std::abs(na.dot(mesh.Centroid(b) - mesh.Centroid(a))) > options.offset_tolerance_m)
      continue;
    const int ra = find(a), rb = find(b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::map<int, std::size_t> index;
  std::vector<PlanarPolygon> all;
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t) {
    const int r = find(static_cast<int>(t));
    auto [it, inserted] = index.try_emplace(r, all.size());
    if (inserted) {
      PlanarPolygon p;
      p.normal = mesh.normals[t];
      p.offset = p.normal.dot(mesh.Vertex(t, 0));
      p.material = mesh.material.empty() ? 0 : mesh.material[t];
      all.push_back(p);
    }
    all[it->second].triangles.push_back(static_cast<int>(t));
    all[it->second].area += mesh.Area(t);
  }
  std::vector<PlanarPolygon> kept;
  for (PlanarPolygon& p : all)
    if (p.area >= options.min_area_m2) kept.push_back(std::move(p));
  return kept;
}

bool PolygonContains(const Mesh& mesh, const PlanarPolygon& polygon, const Vec3& p, double tol) {
  for (int t : polygon.triangles) {
    const Vec3& a = mesh.Vertex(t, 0);
    const Vec3& b = mesh.Vertex(t, 1);
    const Vec3& c = mesh.Vertex(t, 2);
    const Vec3& n = mesh.normals[t];
    // Inside when p is on the inner side of each edge (edge normals in the plane), within tol.
    const Vec3* v[3] = {&a, &b, &c};
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      const Vec3 edge = *v[(k + 1) % 3] - *v[k];
      const Vec3 inward = n.cross(edge).normalized();
      inside = inward.dot(p - *v[k]) >= -tol;
    }
    if (inside) return true;
  }
  return false;
}

}  // namespace diffloc
