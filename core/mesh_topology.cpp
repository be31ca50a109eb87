#include "core/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace diffloc {

MeshTopology BuildTopology(const Mesh& mesh) {
  MeshTopology topo;
  std::unordered_map<std::uint64_t, int> index;
  index.reserve(mesh.triangles.size() * 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      const std::uint64_t key =
          (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
      auto [it, inserted] = index.try_emplace(key, static_cast<int>(topo.edges.size()));
      if (inserted) topo.edges.push_back({a, b, {}});
      topo.edges[it->second].triangles.push_back(static_cast<int>(t));
    }
  }
  // Deterministic order, independent of hashing.
  std::sort(topo.edges.begin(), topo.edges.end(), [](const MeshEdge& x, const MeshEdge& y) {
    return x.v0 != y.v0 ? x.v0 < y.v0 : x.v1 < y.v1;
  });

  // Union-find over manifold edges.
  std::vector<int> parent(mesh.triangles.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const MeshEdge& e : topo.edges) {
    if (e.IsBoundary()) ++topo.num_boundary_edges;
    if (e.IsNonManifold()) ++topo.num_non_manifold_edges;
    if (e.IsManifold()) {
      const int ra = find(e.triangles[0]), rb = find(e.triangles[1]);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  topo.component.assign(mesh.triangles.size(), -1);
  std::vector<int> root_to_component(mesh.triangles.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int r = find(static_cast<int>(t));
    if (root_to_component[r] < 0) root_to_component[r] = topo.num_components++;
    topo.component[t] = root_to_component[r];
  }
  topo.component_closed.assign(topo.num_components, true);
  for (const MeshEdge& e : topo.edges)
    if (!e.IsManifold())
      for (int t : e.triangles) topo.component_closed[topo.component[t]] = false;
  return topo;
}

}  // namespace diffloc
