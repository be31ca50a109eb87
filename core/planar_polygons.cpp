#include "core/planar_polygons.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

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

std::vector<PlanarPolygon> FitPlanarRegions(const Mesh& mesh,
                                            const PlanarPolygonOptions& options) {
  const MeshTopology topo = BuildTopology(mesh);
  const std::size_t n = mesh.NumTriangles();
  std::vector<std::vector<int>> neighbours(n);
  for (const MeshEdge& e : topo.edges) {
    if (!e.IsManifold()) continue;
    neighbours[e.triangles[0]].push_back(e.triangles[1]);
    neighbours[e.triangles[1]].push_back(e.triangles[0]);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return mesh.Area(a) > mesh.Area(b); });
  const double cos_tol = std::cos(options.angle_tolerance_rad);
  std::vector<bool> taken(n, false);
  std::vector<PlanarPolygon> grown;
  for (int seed : order) {
    if (taken[seed]) continue;
    // Running sums: Σ A n (normal), Σ A c (centroid), Σ A.
    Vec3 sum_normal = mesh.Area(seed) * mesh.normals[seed];
    Vec3 sum_centroid = mesh.Area(seed) * mesh.Centroid(seed);
    double sum_area = mesh.Area(seed);
    PlanarPolygon p;
    p.material = mesh.material.empty() ? 0 : mesh.material[seed];
    std::vector<int> queue{seed};
    taken[seed] = true;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      p.triangles.push_back(queue[q]);
      for (int u : neighbours[queue[q]]) {
        if (taken[u]) continue;
        const Vec3 normal = sum_normal.normalized();
        const Vec3 centroid = sum_centroid / sum_area;
        double off_plane = 0;  // the triangle's farthest vertex from the running plane
        for (int v = 0; v < 3; ++v)
          off_plane = std::max(off_plane, std::abs(normal.dot(mesh.Vertex(u, v) - centroid)));
        const bool on_plane = off_plane <= options.offset_tolerance_m;
        const bool parallel =
            mesh.normals[u].dot(normal) >= cos_tol &&
            std::abs(normal.dot(mesh.Centroid(u) - centroid)) <= options.offset_tolerance_m;
        if (!on_plane && !parallel) continue;
        taken[u] = true;
        queue.push_back(u);
        sum_normal += mesh.Area(u) * mesh.normals[u];
        sum_centroid += mesh.Area(u) * mesh.Centroid(u);
        sum_area += mesh.Area(u);
      }
    }
    p.area = sum_area;
    p.normal = sum_normal.norm() > 0 ? Vec3(sum_normal.normalized()) : mesh.normals[seed];
    p.offset = p.normal.dot(sum_centroid / sum_area);
    grown.push_back(std::move(p));
  }
  // A noisy mesh's outlying vertices (a 1 cm jitter has some beyond 3σ) leave small islands
  // inside a region. Smallest first, an island joins a larger neighbouring region when every one
  // of its triangles' centroids lies on that region's plane (within the offset tolerance).
  std::vector<int> region(n, -1);
  for (std::size_t r = 0; r < grown.size(); ++r)
    for (int t : grown[r].triangles) region[t] = static_cast<int>(r);
  std::vector<int> by_area(grown.size());
  std::iota(by_area.begin(), by_area.end(), 0);
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](int a, int b) { return grown[a].area < grown[b].area; });
  std::vector<bool> absorbed(grown.size(), false);
  for (int r : by_area) {
    std::vector<int> candidates;
    for (int t : grown[r].triangles)
      for (int u : neighbours[t])
        if (region[u] != r && grown[region[u]].area > grown[r].area) candidates.push_back(region[u]);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (int q : candidates) {
      bool on_plane = true;
      for (int t : grown[r].triangles)
        on_plane = on_plane && std::abs(grown[q].SignedDistance(mesh.Centroid(t))) <=
                                   options.offset_tolerance_m;
      if (!on_plane) continue;
      for (int t : grown[r].triangles) region[t] = q;
      grown[q].triangles.insert(grown[q].triangles.end(), grown[r].triangles.begin(),
                                grown[r].triangles.end());
      grown[q].area += grown[r].area;
      absorbed[r] = true;
      break;
    }
  }
  std::vector<PlanarPolygon> kept;
  for (std::size_t r = 0; r < grown.size(); ++r) {
    if (absorbed[r] || grown[r].area < options.min_area_m2) continue;
    std::sort(grown[r].triangles.begin(), grown[r].triangles.end());
    kept.push_back(std::move(grown[r]));
  }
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
