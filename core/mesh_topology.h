// diffloc: edge adjacency of a mesh — boundary and non-manifold edges, connected components.
#pragma once

#include <cstddef>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// One undirected edge (v0 < v1) and the triangles that use it.
struct MeshEdge {
  int v0 = 0;
  int v1 = 0;
  std::vector<int> triangles;

  bool IsBoundary() const { return triangles.size() == 1; }
  bool IsManifold() const { return triangles.size() == 2; }
  bool IsNonManifold() const { return triangles.size() > 2; }
};

// Edge adjacency. A reconstruction has boundary and non-manifold edges; they are reported, not
// treated as errors (DESIGN §4).
struct MeshTopology {
  std::vector<MeshEdge> edges;
  std::size_t num_boundary_edges = 0;
  std::size_t num_non_manifold_edges = 0;
  // Connected components over manifold edges; `component[t]` for triangle t.
  std::vector<int> component;
  int num_components = 0;
  // A component is closed when none of its edges is a boundary edge.
  std::vector<bool> component_closed;

  bool IsClosed() const { return num_boundary_edges == 0 && num_non_manifold_edges == 0; }
};

MeshTopology BuildTopology(const Mesh& mesh);

}  // namespace diffloc
