// The path search's sequences (DESIGN §6.1): which reflector or edge may follow which, the
// search's size, and the receiver's side of the search with each sequence unfolded.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/propagation_paths.h"  // PathFinder: the search is part of it

namespace diffloc {

PathFinder::Isometry PathFinder::Isometry::ThenMirror(const Vec3& n, double d) const {
  const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
  return {A * M, A * (2.0 * d * n) + b};
}

void PathFinder::BuildSearch() {
  // Which element may follow which: a necessary condition of Locate's validity tests (a
  // reflection's neighbours lie in front of its plane, a diffraction's in the air around its
  // edge), tested on the elements' points with a lenient margin, so pruning never drops a path.
  const int E = NumElements();
  std::vector<std::vector<Vec3>> points(E);
  for (int k = 0; k < E; ++k) {
    const Element e = ElementAt(k);
    if (e.diffraction) {
      const Wedge& w = wedges_[e.index];
      points[k] = {w.a, w.b, 0.5 * (w.a + w.b)};
    } else {
      for (int t : polygons_[e.index].triangles)
        for (int v = 0; v < 3; ++v) points[k].push_back(mesh_.Vertex(t, v));
    }
  }
  const double margin = std::max(1e-6, options_.surface_tolerance_m);
  auto roughly_faces = [&](const Element& e, const Vec3& p) {
    if (!e.diffraction) return polygons_[e.index].SignedDistance(p) > -margin;
    return wedges_[e.index].InAir(p, margin);
  };
  std::vector<std::vector<char>> sees(E, std::vector<char>(E, 0));  // sees[a][b]: b in front of a
  for (int a = 0; a < E; ++a)
    for (int b = 0; b < E; ++b) {
      if (a == b) continue;
      const Element ea = ElementAt(a);
      for (const Vec3& p : points[b])
        if (roughly_faces(ea, p)) {
          sees[a][b] = 1;
          break;
        }
    }
  facing_.assign(static_cast<std::size_t>(E) * E, 0);
  for (int a = 0; a < E; ++a)
    for (int b = 0; b < E; ++b) facing_[a * E + b] = sees[a][b] && sees[b][a];

  // The search's size after pruning: walks along facing pairs, counted by length and by the
  // diffractions used. Refuse a mesh on which it would not finish instead of hanging.
  const int D = options_.max_diffractions;
  std::vector<double> count(static_cast<std::size_t>(E) * (D + 1), 0.0), next(count.size());
  for (int k = 0; k < E; ++k) {
    const int d = ElementAt(k).diffraction;
    if (d <= D) count[k * (D + 1) + d] = 1;
  }
  for (int length = 1; length <= options_.max_order; ++length) {
    for (double c : count) search_size_ += c;
    if (length == options_.max_order) break;
    std::fill(next.begin(), next.end(), 0.0);
    for (int a = 0; a < E; ++a)
      for (int d = 0; d <= D; ++d) {
        const double c = count[a * (D + 1) + d];
        if (c == 0) continue;
        for (int b = 0; b < E; ++b) {
          if (!facing_[a * E + b]) continue;
          const int d2 = d + ElementAt(b).diffraction;
          if (d2 == 2 && length + 1 > options_.max_order_two_diffractions) continue;
          if (d2 <= D) next[b * (D + 1) + d2] += c;
        }
      }
    count.swap(next);
  }
  if (search_size_ > kMaxPathSequences)
    throw InputError("path search: " + std::to_string(polygons_.size()) + " reflectors and " +
                     std::to_string(wedges_.size()) + " wedges at order " +
                     std::to_string(options_.max_order) + " would test about " +
                     std::to_string(static_cast<long long>(search_size_)) +
                     " sequences; lower the order or the diffractions, or simulate on a simpler "
                     "(true) room mesh");
}

PathFinder::ReceiverSide PathFinder::Prepare(const Vec3& receiver) const {
  ReceiverSide side;
  side.receiver = receiver;
  const int E = NumElements();
  // Grow sequences from the receiver's end: the last element faces the receiver, each earlier
  // one faces the one after it.
  std::vector<int> reversed;  // element indices, receiver side first
  std::vector<std::vector<Element>> sequences;
  auto grow = [&](auto&& self, int diffractions) -> void {
    std::vector<Element> sequence;
    for (auto it = reversed.rbegin(); it != reversed.rend(); ++it)
      sequence.push_back(ElementAt(*it));
    sequences.push_back(std::move(sequence));
    if (static_cast<int>(reversed.size()) >= options_.max_order) return;
    const int reflections = static_cast<int>(reversed.size()) - diffractions;
    for (int k = 0; k < E; ++k) {
      const Element e = ElementAt(k);
      if (diffractions + e.diffraction > options_.max_diffractions) continue;
      if (diffractions + e.diffraction == 2 &&
          static_cast<int>(reversed.size()) + 1 > options_.max_order_two_diffractions)
        continue;
      if (reflections + (e.diffraction ? 0 : 1) > options_.max_reflections) continue;
      if (!facing_[k * E + reversed.back()]) continue;  // k comes before reversed.back()
      reversed.push_back(k);
      self(self, diffractions + e.diffraction);
      reversed.pop_back();
    }
  };
  for (int k = 0; k < E; ++k) {
    const Element e = ElementAt(k);
    if (e.diffraction > options_.max_diffractions ||
        (e.diffraction ? 0 : 1) > options_.max_reflections || !Faces(e, receiver))
      continue;
    reversed.assign(1, k);
    grow(grow, e.diffraction);
  }
  // The order of a forward depth-first search (a prefix before its extensions, reflectors
  // before edges), so that paths of equal delay keep one order.
  std::sort(sequences.begin(), sequences.end());
  side.direct = Unfold({}, receiver);
  side.sequences.reserve(sequences.size());
  const int np = static_cast<int>(polygons_.size());
  for (std::vector<Element>& sequence : sequences) {
    Unfolded u = Unfold(std::move(sequence), receiver);
    ReceiverSide::Screen screen;
    const Element& front = u.elements.front();
    screen.first_element = front.diffraction ? np + front.index : front.index;
    if (u.edges.size() == 1) {
      const int i = u.edges[0];
      screen.one_edge = true;
      screen.edge = {u.point[i], u.direction[i]};
      screen.receiver_about_edge = AboutLine(u.point[i], u.direction[i], u.receiver);
      screen.t_min = std::max(kEndTolerance, u.last_edge_t_min);
      screen.t_max = std::min(u.edge_length[0] - kEndTolerance, u.last_edge_t_max);
    }
    if (u.last_edge_t_min > u.last_edge_t_max || screen.t_min > screen.t_max) continue;
    side.sequences.push_back(std::move(u));
    side.screens.push_back(screen);
  }
  return side;
}

PathFinder::Unfolded PathFinder::Unfold(std::vector<Element> elements, const Vec3& receiver) const {
  Unfolded u;
  const std::size_t m = elements.size();
  u.before.resize(m);
  u.direction.resize(m);
  u.point.resize(m);
  Isometry T;
  for (std::size_t i = 0; i < m; ++i) {
    u.before[i] = T;
    if (elements[i].diffraction) {
      const Wedge& w = wedges_[elements[i].index];
      if (u.edges.size() < u.edge_length.size()) u.edge_length[u.edges.size()] = w.Length();
      u.edges.push_back(static_cast<int>(i));
      u.direction[i] = T.Direction(w.e_z);
      u.point[i] = T(w.a);
    } else {
      const PlanarPolygon& poly = polygons_[elements[i].index];
      u.direction[i] = T.Direction(poly.normal);
      u.point[i] = T(poly.offset * poly.normal);
      T = T.ThenMirror(poly.normal, poly.offset);
    }
  }
  u.receiver = T(receiver);
  u.elements = std::move(elements);
  ReceiverSideRange(&u);
  return u;
}

namespace {

// An interval of t, tightened by linear inequalities α t ≤ β.
struct Interval {
  double lo, hi;
  void AtMost(double alpha, double beta) {
    constexpr double kFlat = 1e-12, kSlackM = 1e-9;  // against rounding: never too tight
    if (std::abs(alpha) < kFlat) {
      if (beta < -kSlackM) hi = -std::numeric_limits<double>::infinity();
    } else if (alpha > 0) {
      hi = std::min(hi, beta / alpha);
    } else {
      lo = std::max(lo, beta / alpha);
    }
  }
};

}  // namespace

void PathFinder::ReceiverSideRange(Unfolded* u_out) const {
  Unfolded& u = *u_out;
  if (u.edges.empty()) return;
  if (!options_.prune_early) {
    u.last_edge_t_min = -std::numeric_limits<double>::infinity();
    u.last_edge_t_max = std::numeric_limits<double>::infinity();
    return;
  }
  const int last = u.edges.back();
  const Vec3& a = u.point[last];
  const Vec3& e = u.direction[last];
  const Vec3& R = u.receiver;
  Interval t{0, wedges_[u.elements[last].index].Length()};
  const double margin = ReflectorMarginM();
  for (std::size_t j = last + 1; j < u.elements.size(); ++j) {
    // The leg from Q(t) = a + t e to R crosses the plane n · x = n · p at X = R + λ (Q − R) with
    // λ = h / D(t), h = n · (p − R), D(t) = n · (Q(t) − R) = d0 + t d1.
    const Vec3& n = u.direction[j];
    const double h = n.dot(u.point[j] - R);
    constexpr double kOnPlaneM = 1e-9;  // the receiver on the plane: left to ReflectionPoints
    if (std::abs(h) < kOnPlaneM) continue;
    const Vec3 v0 = a - R;
    const double d0 = n.dot(v0), d1 = n.dot(e);
    // 0 < λ < 1: σ D(t) > |h| with σ the sign of h.
    const double sigma = h > 0 ? 1.0 : -1.0;
    t.AtMost(-sigma * d1, sigma * d0 - std::abs(h));
    // X inside the reflector's bounds: in the world, x_k = g · (X − b) with g the k-th column of
    // the unfolding's A, so lo_k ≤ w0 + λ g · V(t) ≤ hi_k, V(t) = v0 + t e; times D/h = 1/λ > 0.
    const Isometry& T = u.before[j];
    const Eigen::AlignedBox3d& box = polygon_bounds_[u.elements[j].index];
    for (int k = 0; k < 3; ++k) {
      const Vec3 g = T.A.col(k);
      const double w0 = g.dot(R - T.b), gv0 = g.dot(v0), ge = g.dot(e);
      const double lo = box.min()[k] - margin - w0, hi = box.max()[k] + margin - w0;
      t.AtMost(lo * d1 / h - ge, gv0 - lo * d0 / h);  // (lo / h) D(t) ≤ g · V(t)
      t.AtMost(ge - hi * d1 / h, hi * d0 / h - gv0);  // g · V(t) ≤ (hi / h) D(t)
    }
  }
  constexpr double kWidenM = 1e-7;  // rounding in the bounds above
  u.last_edge_t_min = t.lo - kWidenM;
  u.last_edge_t_max = t.hi + kWidenM;
}

}  // namespace diffloc
