#include "core/edge_points.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace diffloc {

LineCoordinates AboutLine(const Vec3& a, const Vec3& e, const Vec3& R) {
  const double z = (R - a).dot(e);
  return {z, (R - a - z * e).norm()};
}

double EqualAngleParameter(const Vec3& a, const Vec3& e, const Vec3& P, const LineCoordinates& R) {
  const LineCoordinates p = AboutLine(a, e, P);
  if (p.r + R.r <= 0) return 0.5 * (p.z + R.z);
  return p.z + (R.z - p.z) * p.r / (p.r + R.r);
}

double EqualAngleParameter(const Vec3& a, const Vec3& e, const Vec3& P, const Vec3& R) {
  return EqualAngleParameter(a, e, P, AboutLine(a, e, R));
}

namespace {

// Coordinate descent on L: each edge's point in turn at its equal-angle point for its neighbours.
bool Alternate(const EdgeLine& edge0, const EdgeLine& edge1, const Vec3& S, const Vec3& R,
               std::array<double, 2>* t_out, double tolerance, int max_iterations) {
  std::array<double, 2>& t = *t_out;
  for (int iter = 0; iter < max_iterations; ++iter) {
    t[0] = EqualAngleParameter(edge0.a, edge0.e, S, edge1.a + t[1] * edge1.e);
    const double t1 = EqualAngleParameter(edge1.a, edge1.e, edge0.a + t[0] * edge0.e, R);
    const double change = std::abs(t1 - t[1]);
    t[1] = t1;
    if (change < tolerance && iter > 0) return true;
  }
  return false;
}

// Where the lines cross (edges that share a vertex do), as parameters on each; nothing when they
// pass further apart than 1 nm or are parallel.
std::optional<std::array<double, 2>> Crossing(const EdgeLine& edge0, const EdgeLine& edge1) {
  const double c = edge0.e.dot(edge1.e);
  const double gram = 1 - c * c;
  if (!(gram > 1e-12)) return std::nullopt;
  // The closest points of the lines, a₀ + p e₀ and a₁ + q e₁.
  const Vec3 w0 = edge0.a - edge1.a;
  const double d0 = edge0.e.dot(w0), d1 = edge1.e.dot(w0);
  const double p = (c * d1 - d0) / gram, q = (d1 - c * d0) / gram;
  constexpr double kCrossingM = 1e-9;
  if (!((edge0.a + p * edge0.e - edge1.a - q * edge1.e).norm() < kCrossingM)) return std::nullopt;
  return std::array<double, 2>{p, q};
}

// Whether L is least at the lines' crossing X (parameters `x`): L is not smooth there (|B − A| has
// a kink at A = B), so Newton's method would circle it. X is the least point when 0 is in L's
// subdifferential, i.e. when some w, |w| ≤ 1, has w · e₀ = u₁ · e₀ and w · e₁ = u₃ · e₁ (u₁, u₃
// the unit legs S → X and X → R).
bool LeastAtCrossing(const EdgeLine& edge0, const EdgeLine& edge1, const Vec3& S, const Vec3& R,
                     const std::array<double, 2>& x) {
  const double c = edge0.e.dot(edge1.e);
  const double gram = 1 - c * c;
  const Vec3 X = 0.5 * (edge0.a + x[0] * edge0.e + edge1.a + x[1] * edge1.e);
  const double nS = (X - S).norm(), nR = (R - X).norm();
  if (!(nS > 0 && nR > 0)) return false;
  const double alpha = (X - S).dot(edge0.e) / nS, beta = (R - X).dot(edge1.e) / nR;
  // The least-norm w in span(e₀, e₁): w = a e₀ + b e₁ with [1 c; c 1] [a b]ᵀ = [α β]ᵀ.
  const double a = (alpha - c * beta) / gram, b = (beta - c * alpha) / gram;
  return a * alpha + b * beta <= 1;
}

}  // namespace

TwoEdgeResult ShortestTwoEdgePath(const EdgeLine& edge0, const EdgeLine& edge1, const Vec3& S,
                                  const Vec3& R, std::array<double, 2>* t_out, double tolerance,
                                  int max_alternations) {
  std::array<double, 2>& t = *t_out;
  const std::array<double, 2> start = t;
  auto length = [&](double t0, double t1) {
    const Vec3 A = edge0.a + t0 * edge0.e, B = edge1.a + t1 * edge1.e;
    return (A - S).norm() + (B - A).norm() + (R - B).norm();
  };
  // Newton's method from `t`; false when its model fails (a singular Hessian, or a step that must
  // be halved ten times: near the lines' crossing, whose kink draws the steps in although a lower
  // point lies elsewhere).
  const auto newton = [&] {
    constexpr int kMaxNewtonSteps = 50;
    for (int step = 0; step < kMaxNewtonSteps; ++step) {
      const Vec3 A = edge0.a + t[0] * edge0.e, B = edge1.a + t[1] * edge1.e;
      const Vec3 d1 = A - S, d2 = B - A, d3 = R - B;
      const double n1 = d1.norm(), n2 = d2.norm(), n3 = d3.norm();
      if (!(n1 > 0 && n2 > 0 && n3 > 0)) return false;
      const Vec3 u1 = d1 / n1, u2 = d2 / n2, u3 = d3 / n3;
      const double c10 = u1.dot(edge0.e), c20 = u2.dot(edge0.e);
      const double c21 = u2.dot(edge1.e), c31 = u3.dot(edge1.e);
      // ∇L and its Hessian: ∂²|d|/∂d² = (I − u uᵀ) / |d| for each leg d.
      const double g0 = c10 - c20, g1 = c21 - c31;
      const double h00 = (1 - c10 * c10) / n1 + (1 - c20 * c20) / n2;
      const double h11 = (1 - c21 * c21) / n2 + (1 - c31 * c31) / n3;
      const double h01 = -(edge0.e.dot(edge1.e) - c20 * c21) / n2;
      const double det = h00 * h11 - h01 * h01;
      if (!(det > 1e-12 * h00 * h11) || !std::isfinite(det)) return false;
      const double s0 = -(h11 * g0 - h01 * g1) / det, s1 = -(h00 * g1 - h01 * g0) / det;
      // Step halving keeps L from growing (up to rounding) far from the least point, where the
      // quadratic model may overshoot.
      const double L = n1 + n2 + n3;  // length(t[0], t[1]), from the legs already measured
      double scale = 1;
      while (!(length(t[0] + scale * s0, t[1] + scale * s1) <= L * (1 + 1e-14)))
        if ((scale *= 0.5) < 1e-3) return false;
      t[0] += scale * s0;
      t[1] += scale * s1;
      if (scale == 1 && std::max(std::abs(s0), std::abs(s1)) < tolerance) return true;
    }
    return false;
  };
  const std::optional<std::array<double, 2>> crossing = Crossing(edge0, edge1);
  if (crossing && LeastAtCrossing(edge0, edge1, S, R, *crossing)) {
    t = *crossing;
    return TwoEdgeResult::kAtCrossing;
  }
  if (newton()) return TwoEdgeResult::kFound;
  if (crossing) {
    // Drawn into the kink: start again just off the crossing, downhill (the lowest of 16
    // directions 0.1 mm out), where the descent leads away from it.
    constexpr double kOffM = 1e-4;
    constexpr int kDirections = 16;
    double lowest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kDirections; ++k) {
      const double phi = 2 * std::numbers::pi * k / kDirections;
      const std::array<double, 2> x{(*crossing)[0] + kOffM * std::cos(phi),
                                    (*crossing)[1] + kOffM * std::sin(phi)};
      const double L = length(x[0], x[1]);
      if (L < lowest) {
        lowest = L;
        t = x;
      }
    }
    if (newton()) return TwoEdgeResult::kFound;
  }
  const std::array<double, 2> stalled = t;
  t = start;
  if (Alternate(edge0, edge1, S, R, t_out, tolerance, max_alternations))
    return TwoEdgeResult::kFound;
  constexpr double kNearM = 1e-3;
  if (crossing && std::hypot(stalled[0] - (*crossing)[0], stalled[1] - (*crossing)[1]) < kNearM) {
    t = *crossing;
    return TwoEdgeResult::kAtCrossing;
  }
  return TwoEdgeResult::kNotConverged;
}

}  // namespace diffloc
