// diffloc: box rooms with box obstacles, and their "reconstructed" variant (DESIGN §5.4, §7).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// A box standing on the floor; its bottom is not modelled (the floor is cut around it).
struct BoxObstacle {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  Vec3 size = Vec3::Ones();  // x, y, z extents in metres
  std::string material = "furniture";

  Box3 Bounds() const;
};

// A shoebox room [0, size.x] × [0, size.y] × [0, size.z] with box obstacles on its floor.
struct BoxRoom {
  Vec3 size = Vec3(7.0, 7.0, 3.0);
  std::vector<BoxObstacle> obstacles;
  std::string floor_material = "concrete";
  std::string wall_material = "plaster";
  std::string ceiling_material = "plaster";

  // False (with a reason) for a non-positive size, an obstacle that leaves the room, reaches the
  // ceiling, touches a wall or overlaps or touches another obstacle.
  bool IsValid(std::string* error) const;
};

// The room of the paper's experiments as DESIGN §7 reconstructs it: 7 × 7 × 3 m, one box
// 1.6 × 0.8 × 2.0 m centred at (3.5, 3.5) on the floor.
BoxRoom PaperRoom();

// A built-in room by name ("paper"), or nullopt.
std::optional<BoxRoom> BuiltinRoom(const std::string& name);
std::vector<std::string> BuiltinRoomNames();

// The exact mesh: watertight (one closed 2-manifold: floor cut around the obstacles, which share
// its vertices), normals into the air, each face split only where another face's edge meets it
// (no T-junctions). Throws InputError when !room.IsValid().
Mesh BuildRoomMesh(const BoxRoom& room);

// What a SLAM reconstruction gives instead (DESIGN §5.4).
struct ReconstructionOptions {
  double grid_m = 0.25;           // every face re-tessellated to cells no larger than this
  double jitter_sigma_m = 0.01;   // isotropic Gaussian vertex noise
  int holes = 0;                  // small holes punched into the surfaces
  double hole_radius_m = 0.15;    // triangles with a centroid this close to a hole centre go
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

// The re-tessellated, jittered (and optionally holed) mesh. Deterministic for a seed on a given
// standard library. Without holes it stays watertight.
Mesh BuildReconstructedRoomMesh(const BoxRoom& room, const ReconstructionOptions& options = {});

}  // namespace diffloc
