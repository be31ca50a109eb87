// diffloc: where a diffracted path touches its edges — the points of least unfolded length
// (Fermat's principle; the equal-angle rule of Keller's law of edge diffraction, DESIGN §6.1).
#pragma once

#include <array>

#include "core/mesh.h"

namespace diffloc {

// The point on the line a + t e (e unit) where |P − Q| + |Q − R| is least: the equal-angle point
// (unfold P and R into one plane around the line). Returns t.
double EqualAngleParameter(const Vec3& a, const Vec3& e, const Vec3& P, const Vec3& R);
// R's coordinates about the line: along it from a, z = (R − a)·e, and its distance from it, r.
struct LineCoordinates {
  double z = 0, r = 0;
};
LineCoordinates AboutLine(const Vec3& a, const Vec3& e, const Vec3& R);
// The same with R given by its coordinates about the line (a receiver fixed for many P).
double EqualAngleParameter(const Vec3& a, const Vec3& e, const Vec3& P, const LineCoordinates& R);

// An edge's line a + t e (e unit), as the path search unfolds it.
struct EdgeLine {
  Vec3 a = Vec3::Zero();
  Vec3 e = Vec3::UnitZ();
};

// The two points A = a₀ + t₀ e₀, B = a₁ + t₁ e₁ where the length
//   L(t₀, t₁) = |A − S| + |B − A| + |R − B|
// of a path S → edge 0 → edge 1 → R is least; at that point each edge sees equal angles. L is
// a sum of norms of affine maps, so convex, and its least point is the one fixed point of the
// alternation of EqualAngleParameter on each edge. Found by Newton's method on ∇L = 0 with step
// halving from `t` (on input: a start, e.g. the edges' midpoints), which converges in a few
// steps where the alternation, on the close edges of a thick obstacle, needs hundreds.
// Where the lines cross (edges sharing a vertex), L has a kink at the crossing X: when X is the
// least point (a subgradient test) there is no two-edge path (kAtCrossing, `t` at X). When
// Newton's steps are drawn into X although L is lower elsewhere, Newton starts again just off X,
// downhill. Where Newton's model still fails, the alternation (at most `max_alternations`)
// decides; when that does not converge either and Newton's restart stalled within 1 mm of X, the
// least point is taken to be X too: on the cluttered room's ceiling corners the subgradient test
// misses by 0.1 % there, and the least point lies closer to X than the steps resolve. `t` holds
// the last iterate, or X.
enum class TwoEdgeResult {
  kFound,         // the parameters changed by less than `tolerance` (units of a, S, R) at the end
  kAtCrossing,    // the least point is the lines' crossing: no path over two edges
  kNotConverged,  // neither Newton's method nor the alternation converged
};
TwoEdgeResult ShortestTwoEdgePath(const EdgeLine& edge0, const EdgeLine& edge1, const Vec3& S,
                                  const Vec3& R, std::array<double, 2>* t, double tolerance = 1e-13,
                                  int max_alternations = 1000);

}  // namespace diffloc
