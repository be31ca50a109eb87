#include "core/utd.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/bands.h"
#include "core/mesh.h"

namespace diffloc {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

TEST(TransitionFunction, LimitsAndContinuityAcrossTheSeriesSwitch) {
  EXPECT_EQ(TransitionFunction(0.0), cd(0.0));
  // Small X: F ≈ √(πX) e^{jπ/4} − 2jX.
  const double x = 1e-6;
  EXPECT_NEAR(std::abs(TransitionFunction(x) - std::sqrt(kPi * x) * std::polar(1.0, kPi / 4) +
                       cd(0, 2 * x)),
              0.0, 1e-8);
  // Large X: F → 1 + j/(2X).
  EXPECT_NEAR(std::abs(TransitionFunction(1e4) - cd(1.0, 0.5e-4)), 0.0, 1e-8);
  // The two evaluations meet at X = 4, and the continued fraction agrees with the asymptotic
  // series Σ (−1)^m (2m−1)!!/(2jX)^m where that is accurate (X = 60: ~1e-26).
  EXPECT_NEAR(std::abs(TransitionFunction(4.0 - 1e-12) - TransitionFunction(4.0)), 0.0, 1e-11);
  cd asymptotic = 1.0, term = 1.0;
  for (int m = 1; m < 40; ++m) {
    term *= -(2.0 * m - 1.0) / (2.0 * cd(0, 1) * 60.0);
    asymptotic += term;
  }
  EXPECT_NEAR(std::abs(TransitionFunction(60.0) - asymptotic), 0.0, 1e-13);
  // |F| rises monotonically towards 1 (no overshoot above ~1.0 beyond X ≈ 1).
  double previous = 0;
  for (double X = 0.001; X < 0.5; X *= 1.5) {
    const double mag = std::abs(TransitionFunction(X));
    EXPECT_GT(mag, previous);
    previous = mag;
  }
}

// An infinite wedge along the z axis through the origin, faces at φ = 0 and φ = nπ; a point
// source and a receiver in cylindrical coordinates. Total field = geometric optics (direct and
// the images in both faces, where they exist) + the UTD diffracted field.
struct Cyl {
  double rho, phi, z;
  Vec3 Point() const { return {rho * std::cos(phi), rho * std::sin(phi), z}; }
};

cd FreeField(const Vec3& a, const Vec3& b, double k) {
  const double r = (a - b).norm();
  return std::polar(1.0 / r, -k * r);
}

UtdGeometry Geometry(double n, const Cyl& S, const Cyl& R) {
  const double zq = S.z + (R.z - S.z) * S.rho / (S.rho + R.rho);  // equal angles on the edge
  const Vec3 q(0, 0, zq);
  UtdGeometry g;
  g.n = n;
  g.phi_source = S.phi;
  g.phi_receiver = R.phi;
  g.s_source = (S.Point() - q).norm();
  g.s_receiver = (R.Point() - q).norm();
  g.beta0 = std::acos((zq - S.z) / g.s_source);
  return g;
}

cd TotalField(double n, const Cyl& S, const Cyl& R, double k) {
  cd p = UtdDiffractedPressure(Geometry(n, S, R), k);
  if (std::abs(R.phi - S.phi) < kPi) p += FreeField(S.Point(), R.Point(), k);
  // Image in face 1 (φ = 0) and in face 2 (φ = nπ): a rigid face reflects with +1.
  if (R.phi + S.phi < kPi) p += FreeField(Cyl{S.rho, -S.phi, S.z}.Point(), R.Point(), k);
  if (R.phi + S.phi > (2 * n - 1) * kPi)
    p += FreeField(Cyl{S.rho, 2 * n * kPi - S.phi, S.z}.Point(), R.Point(), k);
  return p;
}

// The field at φ_b ± 1e-4 rad differs by its jump plus its smooth change over 2e-4 rad (at 8 kHz
// the receiver moves 0.6 mm, a phase change of 0.09 rad between interfering paths). The smooth
// part is estimated from the one-sided differences over the next 2e-4 rad on each side and
// removed; what remains is the discontinuity, which must be below 1 % of the field.
void ExpectContinuousAt(double n, const Cyl& S, double rho, double z, double phi_boundary) {
  constexpr double h = 1e-4;
  for (int b = 0; b < kNumBands; ++b) {
    const double k = Wavenumber(b, kDefaultSpeedOfSound);
    auto p = [&](double offset) { return TotalField(n, S, {rho, phi_boundary + offset, z}, k); };
    const cd across = p(h) - p(-h);
    const cd smooth = 0.5 * ((p(3 * h) - p(h)) + (p(-h) - p(-3 * h)));
    EXPECT_LE(std::abs(across - smooth) / std::abs(p(-h)), 0.01)
        << "n=" << n << " boundary at " << phi_boundary * 180 / kPi << " deg, band "
        << kBandCentresHz[b] << " Hz";
  }
}

// The table's promise: relative error below 1e-4 against the exact F over the whole tabulated
// range, sampled off the table's nodes (between them the interpolation error is largest), and
// the exact value outside it.
// F(X) for X ≥ 4 from Laplace's continued fraction for erfc, as TransitionFunction's comment
// states it, but with 400 terms in long double: the reference for its shorter double evaluation.
std::complex<long double> LongContinuedFraction(double X) {
  const long double u = std::sqrt(static_cast<long double>(X));
  const std::complex<long double> e = std::polar(1.0L, std::numbers::pi_v<long double> / 4);
  const std::complex<long double> z = u * e;
  std::complex<long double> t = 0.0L;
  for (int m = 400; m >= 1; --m) t = (0.5L * m) / (z + t);
  return u * e / (z + t);
}

TEST(TransitionFunction, DoubleContinuedFractionAgreesWithALongOne) {
  double worst = 0;
  for (double X = 4.0; X < 1e6; X *= 1.01) {
    const std::complex<long double> ref = LongContinuedFraction(X);
    const cd value = TransitionFunction(X);
    const cd exact(static_cast<double>(ref.real()), static_cast<double>(ref.imag()));
    worst = std::max(worst, std::abs(value - exact) / std::abs(exact));
  }
  EXPECT_LT(worst, 1e-15);
}

// The forward scoring's tabulated coefficient (one logarithm per term, none per wavenumber; its
// cotangents and arguments by angle sums) is the tabulated UtdCoefficient to rounding, in the lit
// region, in the shadow and at a boundary.
TEST(UtdCoefficientAt, TabulatedIsTheTabulatedCoefficient) {
  const double kPi = 3.14159265358979323846;
  for (const UtdGeometry& g :
       {UtdGeometry{1.5, 0.4, 4.0, 1.3, 2.1, 1.2}, UtdGeometry{1.75, 0.3, 2.0, 0.7, 0.5, 3.0},
        UtdGeometry{1.5, 0.5, 0.5 + kPi, 1.57, 1.0, 1.0},
        UtdGeometry{2.0, 0.0, 1.0, 2.5, 4, 0.2}}) {
    const UtdCoefficientAt D(g);
    const UtdCoefficientAt fast(g, UtdWedgeAngles(g.n));  // by angle sums
    for (double k : {9.2, 18.3, 36.6, 73.3, 500.0}) {
      const std::complex<double> want = D(k, true);
      ASSERT_GT(std::abs(want), 0.0);
      EXPECT_LT(std::abs(D.Tabulated(UtdWavenumber(k)) - want) / std::abs(want), 1e-12)
          << g.n << " " << g.phi_source << " " << g.phi_receiver << " k " << k;
      EXPECT_LT(std::abs(fast.Tabulated(UtdWavenumber(k)) - want) / std::abs(want), 1e-12)
          << g.n << " " << g.phi_source << " " << g.phi_receiver << " k " << k;
    }
  }
}

TEST(TransitionFunction, TabulatedAgreesWithTheExactFunction) {
  double worst = 0;
  for (double log_x = -7.0; log_x <= 7.0; log_x += 0.0137) {
    const double X = std::pow(10.0, log_x);
    const std::complex<double> exact = TransitionFunction(X);
    const std::complex<double> table = TabulatedTransitionFunction(X);
    worst = std::max(worst, std::abs(table - exact) / std::abs(exact));
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(TabulatedTransitionFunction(0.0), std::complex<double>(0.0));
  // UTD coefficients from the table match the exact ones to the same order.
  const UtdGeometry g{1.5, 0.4, 4.0, 1.3, 2.1, 1.2};
  for (double k : {2.0, 20.0, 200.0}) {
    const auto exact = UtdCoefficient(g, k);
    EXPECT_LT(std::abs(UtdCoefficient(g, k, true) - exact) / std::abs(exact), 1e-4) << k;
  }
}

TEST(Utd, TotalFieldIsContinuousAcrossShadowAndReflectionBoundaries) {
  for (double n : {1.5, 2.0, 1.25}) {
    // Source near face 1: shadow boundary φ′ + π, face-1 reflection boundary π − φ′.
    const Cyl S1{2.0, 40 * kPi / 180, 0.3};
    ExpectContinuousAt(n, S1, 3.0, 1.1, S1.phi + kPi);
    ExpectContinuousAt(n, S1, 3.0, 1.1, kPi - S1.phi);
    // Source near face 2: shadow boundary φ′ − π, face-2 reflection boundary (2n − 1)π − φ′.
    const Cyl S2{1.5, n * kPi - 30 * kPi / 180, -0.4};
    ExpectContinuousAt(n, S2, 2.5, 0.2, S2.phi - kPi);
    ExpectContinuousAt(n, S2, 2.5, 0.2, (2 * n - 1) * kPi - S2.phi);
  }
}

TEST(Utd, ExactlyOnTheBoundaryIsFiniteAndBetweenTheTwoSides) {
  const double n = 1.5, k = Wavenumber(5, kDefaultSpeedOfSound);
  const Cyl S{2.0, 40 * kPi / 180, 0.3};
  const cd d = UtdCoefficient(Geometry(n, S, {3.0, S.phi + kPi, 1.1}), k);
  EXPECT_TRUE(std::isfinite(d.real()) && std::isfinite(d.imag()));
  const cd lit = UtdCoefficient(Geometry(n, S, {3.0, S.phi + kPi - 1e-9, 1.1}), k);
  const cd dark = UtdCoefficient(Geometry(n, S, {3.0, S.phi + kPi + 1e-9, 1.1}), k);
  EXPECT_NEAR(std::abs(d - 0.5 * (lit + dark)), 0.0, 1e-6 * std::abs(lit));
  // The limit used within 1e-7 rad of the pole agrees with the direct product just outside it.
  for (double side : {-1.0, 1.0}) {
    const cd limit = UtdCoefficient(Geometry(n, S, {3.0, S.phi + kPi + side * 1e-9, 1.1}), k);
    const cd direct = UtdCoefficient(Geometry(n, S, {3.0, S.phi + kPi + side * 1e-6, 1.1}), k);
    EXPECT_NEAR(std::abs(limit - direct), 0.0, 1e-4 * std::abs(direct));
  }
}

TEST(Utd, Reciprocity) {
  for (double n : {1.5, 2.0}) {
    for (int b = 0; b < kNumBands; ++b) {
      const double k = Wavenumber(b, kDefaultSpeedOfSound);
      const Cyl S{1.7, 0.4, -0.2}, R{2.9, n * kPi - 0.7, 0.9};
      const cd forward = UtdDiffractedPressure(Geometry(n, S, R), k);
      const cd backward = UtdDiffractedPressure(Geometry(n, R, S), k);
      EXPECT_NEAR(std::abs(forward - backward), 0.0, 1e-9 * std::abs(forward));
    }
  }
}

// Insertion loss of a thin screen (half-plane, n = 2) against Kurze & Anderson's fit of
// Maekawa's measurements, IL = 5 + 20 log10(√(2πN) / tanh √(2πN)), N = 2δ/λ.
TEST(Utd, ThinScreenInsertionLossFollowsKurzeAnderson) {
  const double a = 2.0, f = 1000.0, c = kDefaultSpeedOfSound, k = 2 * kPi * f / c;
  const double lambda = c / f;
  for (double N : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    const double delta = N * lambda / 2;
    const double h = std::sqrt((a + delta / 2) * (a + delta / 2) - a * a);
    const double alpha = std::atan2(a, h);
    const Cyl S{std::hypot(a, h), alpha, 0}, R{std::hypot(a, h), 2 * kPi - alpha, 0};
    const double free = 1.0 / (2 * a);
    const double il =
        20 * std::log10(free / std::abs(UtdDiffractedPressure(Geometry(2.0, S, R), k)));
    const double x = std::sqrt(2 * kPi * N);
    const double ka = 5 + 20 * std::log10(x / std::tanh(x));
    EXPECT_NEAR(il, ka, 3.0) << "N = " << N;
  }
}

TEST(Utd, LowerBandsDiffractMoreIntoTheShadow) {
  const Cyl S{2.0, 0.3, 0}, R{2.5, 1.5 * kPi - 0.2, 0.5};  // deep in the shadow of a 90° wedge
  double previous = 1e9;
  for (int b = 0; b < kNumBands; ++b) {
    const double mag = std::abs(UtdDiffractedPressure(Geometry(1.5, S, R), Wavenumber(b, 343)));
    EXPECT_LT(mag, previous) << kBandCentresHz[b] << " Hz";
    previous = mag;
  }
}

}  // namespace
}  // namespace diffloc
