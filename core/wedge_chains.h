// diffloc: the chains of convex mesh edges that ExtractWedges (core/wedge.h) turns into wedges —
// internal to the wedge extraction: pieces, their least-squares lines, and the stages that join
// chains across a scan's holes and bevels and measure their faces' depth.
#pragma once

#include <array>
#include <numbers>
#include <optional>
#include <vector>

#include "core/mesh.h"
#include "core/mesh_topology.h"
#include "core/wedge.h"

namespace diffloc::wedge_chains {

inline constexpr double kDeg = std::numbers::pi / 180.0;
// Lengths compared with an option (bevel_max_m, min_face_depth_m) get this much slack, so that a
// 5 cm board is a 5 cm board whatever the rounding of its vertices.
inline constexpr double kLengthSlack = 1e-6;

// One convex mesh edge, oriented so that e = t1 × n1.
struct Piece {
  int v0, v1;  // v0 → v1 along e
  int face1, face2;
  Vec3 e, n1, n2;
  double length;
};

// Relabel a piece so that its faces are swapped (which reverses e).
Piece Swapped(const Piece& p);

// Disjoint sets over 0..n-1 whose root is always the smallest member (so groups keep the order of
// their first element).
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<int>(i);
  }
  int Find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void Join(int a, int b) {
    const int ra = Find(a), rb = Find(b);
    if (ra != rb) parent_[std::max(ra, rb)] = std::min(ra, rb);
  }

 private:
  std::vector<int> parent_;
};

// The least-squares line through a chain's vertices: its mean, unit axis (along the first
// piece's e), extent [s_min, s_max] along the axis from the mean and the mesh vertices there,
// the largest distance of a vertex from the line, and the area-weighted face normals (sums, not
// unit).
struct ChainLine {
  Vec3 mean = Vec3::Zero(), axis = Vec3::UnitZ(), n1 = Vec3::Zero(), n2 = Vec3::Zero();
  double s_min = 0, s_max = 0, max_off = 0;
  int end_a = -1, end_b = -1;

  Vec3 End(int k) const { return mean + (k == 0 ? s_min : s_max) * axis; }
  // Every vertex within straightness_m + straightness_fraction × length of the line.
  bool IsStraight(const WedgeOptions& o) const {
    return max_off <= o.straightness_m + o.straightness_fraction * (s_max - s_min);
  }
};

ChainLine FitChainLine(const Mesh& mesh, const std::vector<Piece>& chain);

// Joins chains that continue one another across the triangulation without sharing a vertex (a
// scan's edge broken by a hole, a non-manifold or a flat piece): lines within
// merge_collinear_deg, each one's ends within straightness_m of the other's line, a gap along
// the line of at most merge_gap_m, face normals within merge_normal_deg. A joined group that is
// not straight keeps its chains apart. Chains keep their order of first appearance.
std::vector<std::vector<Piece>> MergeCollinearChains(const Mesh& mesh,
                                                     std::vector<std::vector<Piece>> chains,
                                                     const WedgeOptions& options);

// Each triangle's neighbours across its manifold edges (-1 where there is none).
std::vector<std::array<int, 3>> ManifoldNeighbours(const Mesh& mesh, const MeshTopology& topo);

// A bevel: a real edge that a scan's simplification cut into two parallel convex edges a few
// centimetres apart with a narrow strip of triangles between them. Two chains are one bevel when
// they are parallel (within 15°), overlap along the line by half the shorter one, lie within
// bevel_max_m of each other, and the strip is one surface: a triangle of one chain's side is a
// triangle of, or shares a mesh edge with a triangle of, the other chain's side, the two sides'
// normals within 20°. The pair becomes one chain whose faces are the two outer faces, when the
// two bends add up to the outer faces' angle (within 10°). A thin board's end (two 90° bends,
// outer faces opposite) so becomes one knife edge (θ_w = 0, n = 2) on the board's midline, as
// a thin screen's edge is. Each chain joins at most one other, the nearest first. `normals[k]` is
// set for each joined chain k (area- weighted outer face normals, in the chain's labelling).
std::vector<std::vector<Piece>> CollapseBevels(
    const Mesh& mesh, const std::vector<std::array<int, 3>>& nbr,
    std::vector<std::vector<Piece>> chains, const WedgeOptions& options,
    std::vector<std::optional<std::array<Vec3, 2>>>* normals);

// How deep each of a wedge's two faces is: how far the face's planar region reaches from the
// edge, measured in the face perpendicular to the edge (along t). The region grows from the
// chain's triangles whose normal is within face_normal_deg of the face's normal n[s], across
// manifold edges, to triangles within the same tolerance of n[s] and alongside the edge; the
// search stops once `enough` is reached. `stamp` marks visited triangles (one mark per call).
std::array<double, 2> FaceDepths(const Mesh& mesh, const std::vector<std::array<int, 3>>& nbr,
                                 const std::vector<Piece>& chain, const ChainLine& line,
                                 const std::array<Vec3, 2>& n_raw, double enough, double cos_face,
                                 int mark, std::vector<int>* stamp);

}  // namespace diffloc::wedge_chains
