// A wedge's geometry in its own frame (core/wedge.h): azimuths about the edge, the closest
// point, the bisector, and the air around it.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/wedge.h"

namespace diffloc {

double Wedge::Azimuth(const Vec3& p) const {
  const Vec3 r = p - a;
  double phi = std::atan2(r.dot(n1), r.dot(t1));
  if (phi < 0) phi += 2.0 * std::numbers::pi;
  return phi;
}

Vec3 Wedge::ClosestPoint(const Vec3& p) const {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

Vec3 Wedge::Bisector() const {
  const double half = 0.5 * n * std::numbers::pi;
  return (std::cos(half) * t1 + std::sin(half) * n1).normalized();
}

bool Wedge::InAir(const Vec3& p, double slack_m) const {
  // p is in the air when it lies within slack_m of the edge (r ≤ slack_m, tested after the
  // cheaper first half of the span's test), or unless its azimuth φ lies in the solid's span
  // (nπ + δ, 2π − δ), δ = 1e-9 + asin(slack / r). Without trigonometry, with d = p − a and ρ
  // its distance from the edge's line: the solid side is where p lies behind both faces' planes
  // (d·n₁ < 0 and d·n₂ < 0, which for a convex wedge, n ∈ (1, 2], is φ ∈ (nπ, 2π)); there the
  // angles α = 2π − φ from face 1 and β = φ − nπ from face 2 lie in (0, π), and α > δ exactly
  // when sin(α − δ) = sin α cos δ − cos α sin δ > 0 (likewise β), with ρ sin α = −d·n₁,
  // ρ cos α = d·t₁, ρ sin β = −d·n₂, ρ cos β = d·t₂.
  const Vec3 d = p - a;
  const double below1 = -d.dot(n1), below2 = -d.dot(n2);
  if (!(below1 > 0 && below2 > 0)) return true;
  const double r = (p - ClosestPoint(p)).norm();
  if (r <= slack_m) return true;
  constexpr double kAngle = 1e-9;  // sin and cos of 1e-9 rad, to double precision
  const double q = slack_m > 0 ? std::min(1.0, slack_m / r) : 0.0;  // sin(asin(q))
  const double c = std::sqrt(1.0 - q * q);                          // cos(asin(q))
  const double sin_delta = q + kAngle * c, cos_delta = c - kAngle * q;
  const bool beyond1 = below1 * cos_delta - d.dot(t1) * sin_delta > 0;
  const bool beyond2 = below2 * cos_delta - d.dot(t2) * sin_delta > 0;
  return !(beyond1 && beyond2);
}

}  // namespace diffloc
