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

constexpr double kDeg = std::numbers::pi / 180.0;
// Lengths compared with an option (bevel_max_m, min_face_depth_m) get this much slack, so that a
// 5 cm board is a 5 cm board whatever the rounding of its vertices.
constexpr double kLengthSlack = 1e-6;

// One convex mesh edge, oriented so that e = t1 × n1.
struct Piece {
  int v0, v1;  // v0 → v1 along e
  int face1, face2;
  Vec3 e, n1, n2;
  double length;
};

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

// Relabel a piece so that its faces are swapped (which reverses e).
Piece Swapped(const Piece& p) { return {p.v1, p.v0, p.face2, p.face1, -p.e, p.n2, p.n1, p.length}; }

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

ChainLine FitChainLine(const Mesh& mesh, const std::vector<Piece>& chain) {
  ChainLine line;
  for (const Piece& p : chain)
    for (int v : {p.v0, p.v1}) line.mean += mesh.vertices[v];
  line.mean /= static_cast<double>(2 * chain.size());
  line.axis = chain.front().e;
  if (chain.size() > 1) {
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Piece& p : chain)
      for (int v : {p.v0, p.v1})
        cov += (mesh.vertices[v] - line.mean) * (mesh.vertices[v] - line.mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
    line.axis = solver.eigenvectors().col(2);
    if (line.axis.dot(chain.front().e) < 0) line.axis = -line.axis;
  }
  line.end_a = line.end_b = chain.front().v0;
  for (const Piece& p : chain) {
    for (int v : {p.v0, p.v1}) {
      const Vec3 r = mesh.vertices[v] - line.mean;
      const double s = r.dot(line.axis);
      line.max_off = std::max(line.max_off, (r - s * line.axis).norm());
      if (s <= line.s_min) line.s_min = s, line.end_a = v;
      if (s >= line.s_max) line.s_max = s, line.end_b = v;
    }
    line.n1 += mesh.Area(p.face1) * p.n1;
    line.n2 += mesh.Area(p.face2) * p.n2;
  }
  return line;
}

// Joins chains that continue one another across the triangulation without sharing a vertex (a
// scan's edge broken by a hole, a non-manifold or a flat piece): lines within
// merge_collinear_deg, each one's ends within straightness_m of the other's line, a gap along
// the line of at most merge_gap_m, face normals within merge_normal_deg. A joined group that is
// not straight keeps its chains apart. Chains keep their order of first appearance.
std::vector<std::vector<Piece>> MergeCollinearChains(const Mesh& mesh,
                                                     std::vector<std::vector<Piece>> chains,
                                                     const WedgeOptions& options) {
  std::vector<ChainLine> lines;
  for (const auto& chain : chains) lines.push_back(FitChainLine(mesh, chain));
  const double cos_line = std::cos(options.merge_collinear_deg * kDeg);
  const double cos_normal = std::cos(options.merge_normal_deg * kDeg);
  auto end = [&](int i, int k) { return lines[i].End(k); };
  auto off_line = [&](int i, const Vec3& p) {
    const Vec3 r = p - lines[i].mean;
    return (r - r.dot(lines[i].axis) * lines[i].axis).norm();
  };
  // Sweep over the chains' x extents so that only chains within the gap of each other are
  // compared.
  std::vector<int> order(chains.size());
  std::vector<std::pair<double, double>> x_range(chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i) {
    order[i] = static_cast<int>(i);
    const double x0 = end(i, 0).x(), x1 = end(i, 1).x();
    x_range[i] = {std::min(x0, x1), std::max(x0, x1)};
  }
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return x_range[a].first < x_range[b].first; });
  DisjointSets sets(chains.size());
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const int i = order[oi];
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const int j = order[oj];
      if (x_range[j].first > x_range[i].second + options.merge_gap_m) break;
      const ChainLine& a = lines[i];
      const ChainLine& b = lines[j];
      const double along = a.axis.dot(b.axis);
      if (std::abs(along) < cos_line) continue;
      // b's normals in a's labelling (a reversed line swaps its faces).
      const Vec3 b1 = (along > 0 ? b.n1 : b.n2).normalized();
      const Vec3 b2 = (along > 0 ? b.n2 : b.n1).normalized();
      if (a.n1.normalized().dot(b1) < cos_normal || a.n2.normalized().dot(b2) < cos_normal)
        continue;
      const double tol = options.straightness_m;
      if (off_line(i, end(j, 0)) > tol || off_line(i, end(j, 1)) > tol ||
          off_line(j, end(i, 0)) > tol || off_line(j, end(i, 1)) > tol)
        continue;
      const double s0 = (end(j, 0) - a.mean).dot(a.axis), s1 = (end(j, 1) - a.mean).dot(a.axis);
      const double gap = std::max({0.0, std::min(s0, s1) - a.s_max, a.s_min - std::max(s0, s1)});
      if (gap > options.merge_gap_m) continue;
      sets.Join(i, j);
    }
  }
  std::vector<std::vector<int>> groups(chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i)
    groups[sets.Find(static_cast<int>(i))].push_back(static_cast<int>(i));
  std::vector<std::vector<Piece>> out;
  for (std::size_t i = 0; i < chains.size(); ++i) {
    const std::vector<int>& group = groups[i];
    if (group.empty()) continue;
    if (group.size() == 1) {
      out.push_back(std::move(chains[i]));
      continue;
    }
    std::vector<Piece> joined;
    for (int k : group)
      for (const Piece& p : chains[k])
        joined.push_back(p.e.dot(chains[i].front().e) < 0 ? Swapped(p) : p);
    if (FitChainLine(mesh, joined).IsStraight(options)) {
      out.push_back(std::move(joined));
    } else {
      for (int k : group) out.push_back(std::move(chains[k]));
    }
  }
  return out;
}

// Each triangle's neighbours across its manifold edges (-1 where there is none).
std::vector<std::array<int, 3>> ManifoldNeighbours(const Mesh& mesh, const MeshTopology& topo) {
  std::vector<std::array<int, 3>> nbr(mesh.NumTriangles(), {-1, -1, -1});
  auto add = [&](int t, int u) {
    for (int& slot : nbr[t])
      if (slot < 0) {
        slot = u;
        return;
      }
  };
  for (const MeshEdge& e : topo.edges)
    if (e.IsManifold()) add(e.triangles[0], e.triangles[1]), add(e.triangles[1], e.triangles[0]);
  return nbr;
}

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
    std::vector<std::optional<std::array<Vec3, 2>>>* normals) {
  std::vector<ChainLine> lines;
  for (const auto& chain : chains) lines.push_back(FitChainLine(mesh, chain));
  // Which chains' sides each triangle is on: (chain, side 0 = face1 / 1 = face2).
  std::unordered_map<int, std::vector<std::pair<int, int>>> sides_of;
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (const Piece& p : chains[c]) {
      sides_of[p.face1].push_back({static_cast<int>(c), 0});
      sides_of[p.face2].push_back({static_cast<int>(c), 1});
    }
  const double cos_parallel = std::cos(15.0 * kDeg), cos_strip = std::cos(20.0 * kDeg);
  auto normal = [&](int c, int side) {
    return (side == 0 ? lines[c].n1 : lines[c].n2).normalized();
  };
  auto bend = [&](int c) {
    return std::acos(std::clamp(normal(c, 0).dot(normal(c, 1)), -1.0, 1.0));
  };
  struct Candidate {
    double distance;
    int i, j, side_i, side_j;  // the strip's side of each (in its own labelling)
  };
  std::vector<Candidate> candidates;
  for (std::size_t ci = 0; ci < chains.size(); ++ci) {
    const int i = static_cast<int>(ci);
    std::set<std::tuple<int, int, int>> seen;  // (j, side_i, side_j)
    for (const Piece& p : chains[i])
      for (int side_i : {0, 1}) {
        const int t = side_i == 0 ? p.face1 : p.face2;
        for (int u : {t, nbr[t][0], nbr[t][1], nbr[t][2]}) {
          auto it = sides_of.find(u);  // -1 (no neighbour) is never found
          if (it == sides_of.end()) continue;
          for (const auto& [j, side_j] : it->second)
            if (j > i) seen.insert({j, side_i, side_j});
        }
      }
    for (const auto& [j, side_i, side_j] : seen) {
      const ChainLine& a = lines[i];
      const ChainLine& b = lines[j];
      const double along = a.axis.dot(b.axis);
      if (std::abs(along) < cos_parallel) continue;
      // In i's labelling the strip must be i's face2 and j's face1, or the other way round.
      const int side_j_in_i = along > 0 ? side_j : 1 - side_j;
      if (side_j_in_i == side_i) continue;
      if (normal(i, side_i).dot(normal(j, side_j)) < cos_strip) continue;
      const Vec3 r = b.mean - a.mean;
      const double distance = (r - r.dot(a.axis) * a.axis).norm();
      if (distance > options.bevel_max_m + kLengthSlack) continue;
      const double s0 = (b.End(0) - a.mean).dot(a.axis), s1 = (b.End(1) - a.mean).dot(a.axis);
      const double overlap =
          std::min(a.s_max, std::max(s0, s1)) - std::max(a.s_min, std::min(s0, s1));
      if (overlap < 0.5 * std::min(a.s_max - a.s_min, std::abs(s1 - s0))) continue;
      const double outer =
          std::acos(std::clamp(normal(i, 1 - side_i).dot(normal(j, 1 - side_j)), -1.0, 1.0));
      const double bends = bend(i) + bend(j);
      if (std::abs(outer - bends) > 10.0 * kDeg) continue;
      candidates.push_back({distance, i, j, side_i, side_j});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
  // The chosen pair of each chain (an index into candidates), nearest first.
  std::vector<int> pair_of(chains.size(), -1);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Candidate& c = candidates[k];
    if (pair_of[c.i] < 0 && pair_of[c.j] < 0) pair_of[c.i] = pair_of[c.j] = static_cast<int>(k);
  }
  std::vector<std::vector<Piece>> out;
  normals->clear();
  std::vector<char> done(chains.size(), 0);
  for (std::size_t k = 0; k < chains.size(); ++k) {
    if (done[k]) continue;
    done[k] = 1;
    if (pair_of[k] < 0) {
      out.push_back(std::move(chains[k]));
      normals->push_back(std::nullopt);
      continue;
    }
    const Candidate* c = &candidates[pair_of[k]];
    const int i = c->i, j = c->j;  // i == k: the lower index comes first
    done[j] = 1;
    const bool same_way = lines[i].axis.dot(lines[j].axis) > 0;
    // Outer faces in i's labelling: i's non-strip side and j's (relabelled to i's direction).
    const Vec3 outer_i = c->side_i == 0 ? lines[i].n2 : lines[i].n1;
    const Vec3 outer_j = c->side_j == 0 ? lines[j].n2 : lines[j].n1;
    std::array<Vec3, 2> n = c->side_i == 1 ? std::array<Vec3, 2>{outer_i, outer_j}
                                           : std::array<Vec3, 2>{outer_j, outer_i};
    std::vector<Piece> joined = std::move(chains[i]);
    for (const Piece& p : chains[j]) joined.push_back(same_way ? p : Swapped(p));
    out.push_back(std::move(joined));
    normals->push_back(n);
  }
  return out;
}

// How deep each of a wedge's two faces is: how far the face's planar region reaches from the
// edge, measured in the face perpendicular to the edge (along t). The region grows from the
// chain's triangles whose normal is within face_normal_deg of the face's normal n[s], across
// manifold edges, to triangles within the same tolerance of n[s] and alongside the edge; the
// search stops once `enough` is reached. `stamp` marks visited triangles (one mark per call).
std::array<double, 2> FaceDepths(const Mesh& mesh, const std::vector<std::array<int, 3>>& nbr,
                                 const std::vector<Piece>& chain, const ChainLine& line,
                                 const std::array<Vec3, 2>& n_raw, double enough, double cos_face,
                                 int mark, std::vector<int>* stamp) {
  std::array<double, 2> depth{0, 0};
  for (int s : {0, 1}) {
    const Vec3 n = (n_raw[s] - n_raw[s].dot(line.axis) * line.axis).normalized();
    std::vector<int> queue;
    Vec3 t = n.cross(line.axis);
    double side = 0;
    for (const Piece& p : chain)
      for (int f : {p.face1, p.face2})
        if (mesh.normals[f].dot(n) >= cos_face && (*stamp)[f] != 2 * mark + s) {
          (*stamp)[f] = 2 * mark + s;
          queue.push_back(f);
          side += (mesh.Centroid(f) - line.mean).dot(t);
        }
    if (side < 0) t = -t;
    for (std::size_t q = 0; q < queue.size() && depth[s] < enough; ++q) {
      const int f = queue[q];
      for (int k = 0; k < 3; ++k)
        depth[s] = std::max(depth[s], (mesh.Vertex(f, k) - line.mean).dot(t));
      for (int u : nbr[f]) {
        if (u < 0 || (*stamp)[u] == 2 * mark + s || mesh.normals[u].dot(n) < cos_face) continue;
        const double along = (mesh.Centroid(u) - line.mean).dot(line.axis);
        if (along < line.s_min - enough || along > line.s_max + enough) continue;
        (*stamp)[u] = 2 * mark + s;
        queue.push_back(u);
      }
    }
  }
  return depth;
}

}  // namespace

std::vector<Wedge> ExtractWedges(const Mesh& mesh, const WedgeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("wedge options: " + why);
  const MeshTopology topo = BuildTopology(mesh);
  const double cos_theta_W = std::cos(options.theta_W_deg * kDeg);

  // 1. Convex pieces.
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

  // 2. Chains: union of adjacent pieces (sharing a vertex, continuing in the same direction)
  // whose directions and face normals agree within the merge tolerances.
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

  // A chain that is not straight (a gradually turning rim) falls back to its single pieces.
  std::vector<std::vector<Piece>> straight;
  for (std::vector<Piece>& chain : chains) {
    if (chain.size() > 1 && !FitChainLine(mesh, chain).IsStraight(options)) {
      for (const Piece& p : chain) straight.push_back({p});
      continue;
    }
    straight.push_back(std::move(chain));
  }

  if (options.merge_gap_m > 0) straight = MergeCollinearChains(mesh, straight, options);
  // Both the bevel collapse and the face depths walk the triangles' manifold neighbours.
  std::vector<std::array<int, 3>> nbr;
  if (options.bevel_max_m > 0 || options.min_face_depth_m > 0) nbr = ManifoldNeighbours(mesh, topo);
  std::vector<std::optional<std::array<Vec3, 2>>> bevel_normals(straight.size());
  if (options.bevel_max_m > 0)
    straight = CollapseBevels(mesh, nbr, std::move(straight), options, &bevel_normals);

  std::vector<Wedge> wedges;
  std::vector<double> shallow_face;  // the shallower face's depth (when checked)
  std::vector<int> stamp;
  if (options.min_face_depth_m > 0) stamp.assign(mesh.NumTriangles(), -1);
  const double cos_face = std::cos(options.face_normal_deg * kDeg);
  std::vector<std::array<int, 2>> end_vertices;   // mesh vertex at each wedge's a and b
  std::vector<std::array<Vec3, 2>> face_normals;  // area-weighted n1, n2 before orthogonalising
  for (std::size_t k = 0; k < straight.size(); ++k) {
    const std::vector<Piece>& chain = straight[k];
    // 3. One wedge per chain: least-squares line through the chain's vertices, area-weighted
    // face normals.
    const ChainLine line = FitChainLine(mesh, chain);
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
          FaceDepths(mesh, nbr, chain, line, n, options.min_face_depth_m, cos_face,
                     static_cast<int>(k), &stamp);
      shallow_face.push_back(std::min(d[0], d[1]));
    }
    w.num_pieces = static_cast<int>(chain.size());
    wedges.push_back(w);
  }

  // 4. Corners: where wedges of different directions end at the same mesh vertex (a box's top
  // corner), that vertex's own noise is the endpoint's error along each line, while every line
  // is accurate across itself. The point nearest to all the lines (least squares,
  // Σ(I − d dᵀ)(x − p) = 0) places the corner from all of them; the ends move there and the
  // wedges' directions are re-derived from their ends (a short edge gains the most).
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
