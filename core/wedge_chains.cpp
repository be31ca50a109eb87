#include "core/wedge_chains.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <unordered_map>

namespace diffloc::wedge_chains {

Piece Swapped(const Piece& p) { return {p.v1, p.v0, p.face2, p.face1, -p.e, p.n2, p.n1, p.length}; }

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

}  // namespace diffloc::wedge_chains
