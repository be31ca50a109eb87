// diffloc: orienting face normals into the air (DESIGN §4).
#pragma once

#include <optional>

#include "core/mesh.h"
#include "core/mesh_topology.h"

namespace diffloc {

struct NormalOrientationOptions {
  // A point in the air (e.g. the robot). Tells the room's shell from obstacles and casts the
  // votes for open components; when absent, the largest closed component is the shell and the
  // centre of the mesh's bounds casts the votes.
  std::optional<Vec3> interior_point;
  // Rays cast from the interior point to vote on the orientation of open components.
  int num_vote_rays = 4096;
};

struct NormalOrientationSummary {
  int components = 0;
  int closed_components = 0;
  std::size_t flipped_triangles = 0;
  // Triangles whose winding disagreed with a manifold neighbour even after propagation
  // (a non-orientable patch); left as they were.
  std::size_t inconsistent_edges = 0;
};

// Makes the winding consistent within each connected component (across manifold edges), then
// flips whole components so that normals face into the air:
// - the room's shell faces inwards: the closed component that encloses the interior point, or,
//   when none is given, the closed component with the largest bounds;
// - any other closed component (an obstacle) faces outwards;
// - an open component (a scan) is flipped by the majority vote of rays cast from the interior
//   point: the surfaces they meet should face them; a component no ray reaches is voted on by
//   whether its faces look towards the interior point, weighted by area.
NormalOrientationSummary OrientNormalsIntoAir(Mesh* mesh,
                                              const NormalOrientationOptions& options = {});

}  // namespace diffloc
