// diffloc: box rooms with box obstacles, and their "reconstructed" variant (DESIGN §5.4, §7).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// A box standing on the floor; its bottom is not modelled (the floor is cut around it).
// With a zero x or y extent it is a thin screen: one two-sided rectangle (both faces share its
// vertices), whose free edges are knife edges (n = 2).
struct BoxObstacle {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  Vec3 size = Vec3::Ones();  // x, y, z extents in metres
  std::string material = "furniture";

  Box3 Bounds() const;
  bool IsScreen() const { return size.x() == 0 || size.y() == 0; }
};

// An axis-aligned floor-plan rectangle [x0, x1] × [y0, y1].
struct FloorRect {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  bool Contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};

// A room of height size.z with box obstacles on its floor. Its floor plan is the rectangle
// [0, size.x] × [0, size.y] (a shoebox), or, when `footprint` is given, the union of its
// rectangles (an L-shaped corridor, two rooms joined by a doorway); `size.x, size.y` are then
// ignored. Walls stand on every edge between the plan and the outside, floor to ceiling.
struct BoxRoom {
  Vec3 size = Vec3(7.0, 7.0, 3.0);
  std::vector<FloorRect> footprint;
  std::vector<BoxObstacle> obstacles;
  std::string floor_material = "concrete";
  std::string wall_material = "plaster";
  std::string ceiling_material = "plaster";

  // The plan's rectangles (the shoebox's one when `footprint` is empty).
  std::vector<FloorRect> Plan() const;
  // True when (x, y) is inside the floor plan (strictly, not on a wall).
  bool InPlan(double x, double y) const;
  // True when p is in the air: inside the plan, between floor and ceiling, outside obstacles.
  bool InAir(const Vec3& p) const;

  // False (with a reason) for a non-positive size or empty rectangle, an obstacle that is not
  // strictly inside one plan rectangle, reaches the ceiling, or overlaps or touches another.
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
  double grid_m = 0.25;         // every face re-tessellated to cells no larger than this
  double jitter_m = 0.01;       // isotropic Gaussian vertex noise
  int holes = 0;                // small holes punched into the surfaces
  double hole_radius_m = 0.15;  // triangles with a centroid this close to a hole centre go
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

// The re-tessellated, jittered (and optionally holed) mesh. Deterministic for a seed on a given
// standard library. Without holes it stays watertight.
Mesh BuildReconstructedRoomMesh(const BoxRoom& room, const ReconstructionOptions& options = {});

}  // namespace diffloc
