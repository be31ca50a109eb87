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
  const double r = (p - ClosestPoint(p)).norm();
  if (r <= slack_m) return true;
  const double slack = 1e-9 + (slack_m > 0 ? std::asin(std::min(1.0, slack_m / r)) : 0.0);
  const double phi = Azimuth(p);
  return phi <= n * std::numbers::pi + slack || phi >= 2 * std::numbers::pi - slack;
}

}  // namespace diffloc
