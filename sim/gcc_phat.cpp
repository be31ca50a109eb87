#include "sim/gcc_phat.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace diffloc {

GccPhat::GccPhat(const MicArray& array, double sample_rate_hz, const SrpPhatOptions& options)
    : srp_(array, sample_rate_hz, options), hop_(options.hop) {
  Eigen::Matrix3d BtB = Eigen::Matrix3d::Zero();
  for (std::size_t p = 0; p < srp_.pairs().size(); ++p)
    BtB += srp_.baseline(p) * srp_.baseline(p).transpose();
  const double largest = BtB.trace();
  if (!(BtB.determinant() > 1e-9 * largest * largest * largest))
    throw InputError(
        "gcc-phat: the microphones lie in a plane or on a line; a direction in 3-D "
        "needs baselines in three dimensions");
}

std::vector<ObservedDirection> GccPhat::Hop(const Channels& channels, long long h) {
  return FrameEndingAt(channels, (h + 1) * hop_);
}

std::vector<ObservedDirection> GccPhat::FrameEndingAt(const Channels& channels, long long end) {
  srp_.Correlate(channels, end);
  const std::size_t P = srp_.pairs().size();
  // Step 1: each pair's delay (in 1/interpolation samples, as the baselines are) and weight.
  std::vector<double> tau(P), w(P);
  for (std::size_t p = 0; p < P; ++p) {
    const double reach = srp_.baseline(p).norm();
    const int L = static_cast<int>(std::ceil(reach));
    int best = -L;
    double peak = srp_.CorrelationAt(p, best);
    for (int l = -L + 1; l <= L; ++l) {
      const double r = srp_.CorrelationAt(p, l);
      if (r > peak) {
        best = l;
        peak = r;
      }
    }
    const double r0 = srp_.CorrelationAt(p, best - 1), r1 = srp_.CorrelationAt(p, best),
                 r2 = srp_.CorrelationAt(p, best + 1);
    const double curvature = r0 - 2 * r1 + r2;
    const double offset = curvature < 0 ? std::clamp(0.5 * (r0 - r2) / curvature, -0.5, 0.5) : 0;
    tau[p] = std::clamp(best + offset, -reach, reach);
    w[p] = std::max(r1, 0.0);
  }
  // Step 2: weighted least squares.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Vec3 rhs = Vec3::Zero();
  double weight = 0;
  for (std::size_t p = 0; p < P; ++p) {
    A += w[p] * srp_.baseline(p) * srp_.baseline(p).transpose();
    rhs += w[p] * tau[p] * srp_.baseline(p);
    weight += w[p];
  }
  if (!(weight > 0)) return {};
  const Eigen::LDLT<Eigen::Matrix3d> solve(A);
  const Vec3 u = solve.solve(rhs);
  const double length = u.norm();
  if (!(length > 1e-9) || solve.info() != Eigen::Success) return {};
  const Vec3 direction = u / length;
  // Step 4: the weighted residual variance over P − 3 degrees of freedom (weights of mean 1).
  double residual = 0;
  for (std::size_t p = 0; p < P; ++p) {
    const double r = srp_.baseline(p).dot(u) - tau[p];
    residual += w[p] * r * r;
  }
  const double s2 = residual / weight * P / std::max<double>(P - 3, 1);
  const Eigen::Matrix3d covariance = s2 * (weight / P) * A.inverse();
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - direction * direction.transpose();
  const double sigma = std::sqrt(std::max(0.0, (across * covariance * across).trace() / 2));
  constexpr double kDeg = 180.0 / std::numbers::pi;
  ObservedDirection found(direction, srp_.EnergyAt(direction));
  found.spread_deg = std::clamp(std::atan2(sigma, length) * kDeg, 0.1, 90.0);
  return {found};
}

}  // namespace diffloc
