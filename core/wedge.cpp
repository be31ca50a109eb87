#include "core/wedge.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <tuple>
#include <unordered_map>

#include "core/error.h"
#include "core/mesh_topology.h"
#include "core/option_check.h"
#include "core/wedge_chains.h"

namespace diffloc {

bool WedgeOptions::IsValid(std::string* error) const {
  // Named as in a localizer parameter file (min_length_m is min_wedge_length_m there, merge_gap_m
  // wedge_merge_gap_m, merge_collinear_deg wedge_merge_collinear_deg, bevel_max_m
  // wedge_bevel_max_m).
  const OptionCheck c(error);
  return c.InRange("theta_W_deg", theta_W_deg, 0, 180, false, true) &&
         c.InRange("merge_direction_deg", merge_direction_deg, 0, 90, false, true) &&
         c.InRange("merge_normal_deg", merge_normal_deg, 0, 90, false, true) &&
         c.NonNegative("min_wedge_length_m", min_length_m) &&
         c.NonNegative("straightness_m", straightness_m) &&
         c.NonNegative("straightness_fraction", straightness_fraction) &&
         c.NonNegative("wedge_merge_gap_m", merge_gap_m) &&
         c.InRange("wedge_merge_collinear_deg", merge_collinear_deg, 0, 90, false, true) &&
         c.NonNegative("wedge_bevel_max_m", bevel_max_m) &&
         c.NonNegative("wedge_min_face_depth_m", min_face_depth_m) &&
         c.InRange("wedge_face_normal_deg", face_normal_deg, 0, 90, false, true);
}

namespace {

using wedge_chains::ChainLine;
using wedge_chains::DisjointSets;
using wedge_chains::kDeg;
using wedge_chains::kLengthSlack;
using wedge_chains::Piece;
using wedge_chains::Swapped;

int ThirdVertex(const std::array<int, 3>& tri, int a, int b) {
  for (int v : tri)
    if (v != a && v != b) return v;
  return tri[0];
}

bool Forward(const std::array<int, 3>& tri, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == a && tri[(k + 1) % 3] == b) return true;
  return false;
}

// The frame of DESIGN §4 from the edge direction and the two (unorthogonalised) face normals.
void SetFrame(Wedge* w, const Vec3& e_z, const Vec3& n1_raw, const Vec3& n2_raw) {
  w->e_z = e_z;
  w->n1 = (n1_raw - n1_raw.dot(e_z) * e_z).normalized();
  w->n2 = (n2_raw - n2_raw.dot(e_z) * e_z).normalized();
  w->t1 = w->n1.cross(e_z);
  w->t2 = e_z.cross(w->n2);
  const double alpha = std::acos(std::clamp(w->n1.dot(w->n2), -1.0, 1.0));  // between normals
  w->theta_w = std::numbers::pi - alpha;
  w->n = 2.0 - w->theta_w / std::numbers::pi;
}

// Stage 1: every manifold edge whose faces' normals differ by more than θ_W and that is convex
// from the air (a knife edge too), oriented so that t1 = n1 × e points into its first face.
std::vector<Piece> ConvexPieces(const Mesh& mesh, const MeshTopology& topo, double cos_theta_W) {
  std::vector<Piece> pieces;
  for (const MeshEdge& edge : topo.edges) {
    if (!edge.IsManifold()) continue;
    const int A = edge.triangles[0], B = edge.triangles[1];
    const auto& ta = mesh.triangles[A];
    const auto& tb = mesh.triangles[B];
    if (Forward(ta, edge.v0, edge.v1) == Forward(tb, edge.v0, edge.v1)) continue;  // inconsistent
    const Vec3& nA = mesh.normals[A];
    const Vec3& nB = mesh.normals[B];
    if (!(nA.dot(nB) < cos_theta_W)) continue;  // angle between normals not above θ_W
    const Vec3& p0 = mesh.vertices[edge.v0];
    const Vec3& p1 = mesh.vertices[edge.v1];
    const Vec3 pA = mesh.vertices[ThirdVertex(ta, edge.v0, edge.v1)];
    const Vec3 pB = mesh.vertices[ThirdVertex(tb, edge.v0, edge.v1)];
    // Convex from the air: each face's far vertex lies behind the other face's plane. A knife
    // edge (opposite normals, both faces on the same side of the edge) is convex too.
    const double behind = nA.dot((pB - p0).normalized()) + nB.dot((pA - p0).normalized());
    const Vec3 e_edge = (p1 - p0).normalized();
    const Vec3 inA = (pA - p0) - (pA - p0).dot(e_edge) * e_edge;
    const Vec3 inB = (pB - p0) - (pB - p0).dot(e_edge) * e_edge;
    const bool knife = nA.dot(nB) < -1.0 + 1e-9 && inA.dot(inB) > 0;
    if (!(behind < 0) && !knife) continue;
    Vec3 e = (p1 - p0).normalized();
    // t1 = n1 × e must point into face A; otherwise reverse e.
    int v0 = edge.v0, v1 = edge.v1;
    if (nA.cross(e).dot(pA - p0) < 0) {
      e = -e;
      std::swap(v0, v1);
    }
    pieces.push_back({v0, v1, A, B, e, nA, nB, (p1 - p0).norm()});
  }

  return pieces;
}

// Stage 2: chains — unions of adjacent pieces (sharing a vertex, continuing in the same
// direction) whose directions and face normals agree within the merge tolerances, each labelled
// like its first piece; a chain that is not straight (a gradually turning rim) falls back to its
// single pieces.
std::vector<std::vector<Piece>> StraightChains(const Mesh& mesh, const std::vector<Piece>& pieces,
                                               const WedgeOptions& options) {
  std::unordered_map<int, std::vector<int>> at_vertex;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    at_vertex[pieces[i].v0].push_back(static_cast<int>(i));
    at_vertex[pieces[i].v1].push_back(static_cast<int>(i));
  }
  const double cos_dir = std::cos(options.merge_direction_deg * kDeg);
  const double cos_normal = std::cos(options.merge_normal_deg * kDeg);
  DisjointSets sets(pieces.size());
  for (const auto& [vertex, incident] : at_vertex) {
    for (std::size_t i = 0; i < incident.size(); ++i)
      for (std::size_t j = i + 1; j < incident.size(); ++j) {
        const Piece& p = pieces[incident[i]];
        Piece q = pieces[incident[j]];
        if (q.e.dot(p.e) < 0) q = Swapped(q);  // same face labelling as p
        const bool continues = p.v1 == q.v0 || q.v1 == p.v0;
        if (continues && p.e.dot(q.e) >= cos_dir && p.n1.dot(q.n1) >= cos_normal &&
            p.n2.dot(q.n2) >= cos_normal) {
          sets.Join(incident[i], incident[j]);
        }
      }
  }
  std::vector<std::vector<Piece>> chains;
  std::unordered_map<int, std::size_t> chain_of_root;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const int r = sets.Find(static_cast<int>(i));
    auto [it, inserted] = chain_of_root.try_emplace(r, chains.size());
    if (inserted) chains.emplace_back();
    Piece p = pieces[i];
    // Relabel every piece like the chain's first (lowest-index) piece.
    if (!chains[it->second].empty() && p.e.dot(chains[it->second].front().e) < 0) p = Swapped(p);
    chains[it->second].push_back(p);
  }

  std::vector<std::vector<Piece>> straight;
  for (std::vector<Piece>& chain : chains) {
    if (chain.size() > 1 && !wedge_chains::FitChainLine(mesh, chain).IsStraight(options)) {
      for (const Piece& p : chain) straight.push_back({p});
      continue;
    }
    straight.push_back(std::move(chain));
  }

  return straight;
}

// Stage 4, corners: where wedges of different directions end at the same mesh vertex (a box's
// top corner), that vertex's own noise is the endpoint's error along each line, while every line
// is accurate across itself. The point nearest to all the lines (least squares,
// Σ(I − d dᵀ)(x − p) = 0) places the corner from all of them; the ends move there and the
// wedges' directions are re-derived from their ends (a short edge gains the most).
void SnapCorners(const std::vector<std::array<int, 2>>& end_vertices,
                 const std::vector<std::array<Vec3, 2>>& face_normals,
                 std::vector<Wedge>* wedges_out) {
  std::vector<Wedge>& wedges = *wedges_out;
  std::vector<char> snapped(wedges.size(), 0);
  std::unordered_map<int, std::vector<std::pair<int, int>>> ends_at;  // vertex -> (wedge, end)
  for (std::size_t i = 0; i < wedges.size(); ++i)
    for (int end : {0, 1}) ends_at[end_vertices[i][end]].push_back({static_cast<int>(i), end});
  for (const auto& [vertex, ends] : ends_at) {
    if (ends.size() < 2) continue;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Vec3 rhs = Vec3::Zero();
    for (const auto& [i, end] : ends) {
      const Wedge& w = wedges[i];
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - w.e_z * w.e_z.transpose();
      A += P;
      rhs += P * w.a;
    }
    // Nearly parallel lines do not pin the corner down: keep the ends as they are.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(A);
    if (!(solver.eigenvalues()(0) > 0.25)) continue;
    const Vec3 corner = A.ldlt().solve(rhs);
    for (const auto& [i, end] : ends) {
      (end == 0 ? wedges[i].a : wedges[i].b) = corner;
      snapped[i] = 1;
    }
  }
  for (std::size_t i = 0; i < wedges.size(); ++i)
    if (snapped[i] && wedges[i].Length() > 0)
      SetFrame(&wedges[i], (wedges[i].b - wedges[i].a).normalized(), face_normals[i][0],
               face_normals[i][1]);
}

}  // namespace

std::vector<Wedge> ExtractWedges(const Mesh& mesh, const WedgeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("wedge options: " + why);
  const MeshTopology topo = BuildTopology(mesh);
  const double cos_theta_W = std::cos(options.theta_W_deg * kDeg);

  const std::vector<Piece> pieces = ConvexPieces(mesh, topo, cos_theta_W);
  std::vector<std::vector<Piece>> straight = StraightChains(mesh, pieces, options);

  if (options.merge_gap_m > 0)
    straight = wedge_chains::MergeCollinearChains(mesh, straight, options);
  // Both the bevel collapse and the face depths walk the triangles' manifold neighbours.
  std::vector<std::array<int, 3>> nbr;
  if (options.bevel_max_m > 0 || options.min_face_depth_m > 0)
    nbr = wedge_chains::ManifoldNeighbours(mesh, topo);
  std::vector<std::optional<std::array<Vec3, 2>>> bevel_normals(straight.size());
  if (options.bevel_max_m > 0)
    straight =
        wedge_chains::CollapseBevels(mesh, nbr, std::move(straight), options, &bevel_normals);

  std::vector<Wedge> wedges;
  std::vector<double> shallow_face;  // the shallower face's depth (when checked)
  std::vector<int> stamp;
  if (options.min_face_depth_m > 0) stamp.assign(mesh.NumTriangles(), -1);
  const double cos_face = std::cos(options.face_normal_deg * kDeg);
  std::vector<std::array<int, 2>> end_vertices;   // mesh vertex at each wedge's a and b
  std::vector<std::array<Vec3, 2>> face_normals;  // area-weighted n1, n2 before orthogonalising
  for (std::size_t k = 0; k < straight.size(); ++k) {
    const std::vector<Piece>& chain = straight[k];
    // Stage 3: one wedge per chain, the least-squares line through the chain's vertices with
    // area-weighted face normals.
    const ChainLine line = wedge_chains::FitChainLine(mesh, chain);
    Wedge w;
    end_vertices.push_back({line.end_a, line.end_b});
    w.a = line.End(0);
    w.b = line.End(1);
    const std::array<Vec3, 2> n =
        bevel_normals[k] ? *bevel_normals[k] : std::array<Vec3, 2>{line.n1, line.n2};
    SetFrame(&w, line.axis, n[0], n[1]);
    face_normals.push_back({n[0], n[1]});
    if (options.min_face_depth_m > 0) {
      const std::array<double, 2> d =
          wedge_chains::FaceDepths(mesh, nbr, chain, line, n, options.min_face_depth_m, cos_face,
                                   static_cast<int>(k), &stamp);
      shallow_face.push_back(std::min(d[0], d[1]));
    }
    w.num_pieces = static_cast<int>(chain.size());
    wedges.push_back(w);
  }

  SnapCorners(end_vertices, face_normals, &wedges);
  std::vector<Wedge> kept;
  for (std::size_t i = 0; i < wedges.size(); ++i) {
    if (wedges[i].Length() < options.min_length_m) continue;
    if (options.min_face_depth_m > 0 && shallow_face[i] < options.min_face_depth_m - kLengthSlack)
      continue;
    kept.push_back(wedges[i]);
  }
  return kept;
}

}  // namespace diffloc
