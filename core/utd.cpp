#include "core/utd.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace diffloc {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
const cd kJ(0.0, 1.0);

// ∫_0^u e^{−jτ²} dτ = Σ_m (−j)^m u^{2m+1} / (m! (2m+1)), summed in long double: the terms grow
// to about e^{u²} before they shrink; used for u² < 4, where that costs nothing.
std::complex<long double> FresnelSeries(long double u) {
  std::complex<long double> sum = 0, power = u;  // (−j)^m u^{2m+1} / m!
  const std::complex<long double> minus_j_u2(0.0L, -u * u);
  for (int m = 0; m < 200; ++m) {
    const std::complex<long double> term = power / static_cast<long double>(2 * m + 1);
    sum += term;
    // |term| < 1e-22 max(1, |sum|), compared squared (no hypot).
    if (std::norm(term) < 1e-44L * std::max(1.0L, std::norm(sum)) && m > 2) break;
    power *= minus_j_u2 / static_cast<long double>(m + 1);
  }
  return sum;
}

}  // namespace

cd TransitionFunction(double X) {
  if (!(X > 0)) return 0.0;
  if (X >= 4.0) {
    // ∫_u^∞ e^{−jτ²} dτ = (√π/2) e^{−jπ/4} erfc(z), z = e^{jπ/4} u, and for Re z > 0
    // erfc(z) = e^{−z²}/√π · 1/(z + (1/2)/(z + 1/(z + (3/2)/(z + …)))) (Laplace's continued
    // fraction, evaluated backwards). With e^{−z²} = e^{−jX} this gives F(X) = u e^{jπ/4} K(z).
    // In double precision: the backward recurrence is stable, and 6 + 320/X terms agree with a
    // 400-term long double evaluation to 1e-15 relative over X in [4, 1e6] (utd_test).
    const double root = std::sqrt(X);
    const cd z = std::polar(root, kPi / 4.0);
    cd t = 0.0;
    const int terms = std::clamp(static_cast<int>(std::ceil(6.0 + 320.0 / X)), 6, 400);
    // a / w for real a as a·conj(w)/|w|², not libgcc's general complex division (__divdc3, which
    // guards against overflow that |w| ≥ |z| ≥ 2 rules out).
    for (int m = terms; m >= 1; --m) {
      const cd w = z + t;
      t = std::conj(w) * ((0.5 * m) / std::norm(w));
    }
    const cd w = z + t;
    return root * std::polar(1.0, kPi / 4.0) * std::conj(w) / std::norm(w);
  }
  // ∫_0^∞ e^{−jτ²} dτ = (√π / 2) e^{−jπ/4}.
  const long double u = std::sqrt(static_cast<long double>(X));
  const std::complex<long double> total = std::polar(
      std::sqrt(static_cast<long double>(kPi)) / 2.0L, -static_cast<long double>(kPi) / 4.0L);
  const std::complex<long double> tail = total - FresnelSeries(u);
  const std::complex<long double> F = std::complex<long double>(0.0L, 2.0L) * u *
                                      std::complex<long double>(std::polar(1.0, X)) * tail;
  return {static_cast<double>(F.real()), static_cast<double>(F.imag())};
}

std::complex<double> TabulatedTransitionFunction(double X) {
  return X > 0 ? TabulatedTransitionFunction(X, std::log10(X)) : 0.0;
}

std::complex<double> TabulatedTransitionFunction(double X, double log10_X) {
  constexpr double kLogMin = -6, kLogMax = 6;
  constexpr int kPerDecade = 64;
  constexpr int kPoints = static_cast<int>((kLogMax - kLogMin) * kPerDecade) + 1;
  static const std::vector<cd> table = [] {
    std::vector<cd> t(kPoints);
    for (int i = 0; i < kPoints; ++i)
      t[i] = TransitionFunction(std::pow(10.0, kLogMin + static_cast<double>(i) / kPerDecade));
    return t;
  }();
  if (!(X > 0)) return 0.0;
  const double position = (log10_X - kLogMin) * kPerDecade;
  if (position <= 0) return TransitionFunction(X);            // below 1e-6: the series is quick
  if (position >= kPoints - 1) return TransitionFunction(X);  // above 1e6: a dozen terms
  const int i = static_cast<int>(position);
  const double f = position - i;
  return (1.0 - f) * table[i] + f * table[i + 1];
}

// One of the four terms: cot((π + sβ)/(2n)) F(kL a^s(β)), s = ±1, with
// a^s(β) = 2cos²((2nπN^s − β)/2) and N^s the integer nearest (β + sπ)/(2nπ).
// ε = π + s(β − 2nπN^s) is the distance to the term's pole; near it (a shadow or reflection
// boundary) cot ≈ 2n/ε and F ≈ √(πX) e^{jπ/4} − 2jX with X = kLε²/2, so the product tends to
// n [sgn(ε) √(2πkL) e^{jπ/4} − 2j kL ε]. Everything but kL is fixed by the geometry.
UtdCoefficientAt::Term UtdCoefficientAt::MakeTerm(double n, double beta, int s) {
  Term t;
  const double N = std::round((beta + s * kPi) / (2.0 * n * kPi));
  t.eps = kPi + s * (beta - 2.0 * n * kPi * N);
  t.at_pole = std::abs(t.eps) < 1e-7;
  if (t.at_pole) return t;
  const double c = std::cos((2.0 * n * kPi * N - beta) / 2.0);
  t.a = 2.0 * c * c;
  t.tan = std::tan((kPi + s * beta) / (2.0 * n));
  t.cot = 1.0 / t.tan;
  return t;
}

cd UtdCoefficientAt::Value(const Term& t, double kL, bool tabulated) const {
  if (t.at_pole) {
    const double sign = t.eps > 0 ? 1.0 : (t.eps < 0 ? -1.0 : 0.0);
    return n_ *
           (sign * std::sqrt(2.0 * kPi * kL) * std::polar(1.0, kPi / 4.0) - 2.0 * kJ * kL * t.eps);
  }
  const cd F = tabulated ? TabulatedTransitionFunction(kL * t.a) : TransitionFunction(kL * t.a);
  return F / t.tan;
}

UtdWedgeAngles::UtdWedgeAngles(double n_in)
    : n(n_in),
      sin_a(std::sin(kPi / (2.0 * n_in))),
      cos_a(std::cos(kPi / (2.0 * n_in))),
      sin_npi(std::sin(n_in * kPi)),
      cos_npi(std::cos(n_in * kPi)) {}

// MakeTerm's values by angle sums: tan((π + sβ)/(2n)) = tan(A + sB) with A = π/(2n), B = β/(2n),
// and cos((2nπN − β)/2) = cos(nπN) cos(β/2) + sin(nπN) sin(β/2) (|N| ≤ 1 for azimuths in the air).
UtdCoefficientAt::Term UtdCoefficientAt::MakeTerm(const UtdWedgeAngles& w, double beta, int s,
                                                  double sin_b, double cos_b, double sin_half,
                                                  double cos_half) {
  const double n = w.n;
  const double N = std::round((beta + s * kPi) / (2.0 * n * kPi));
  if (std::abs(N) > 1) return MakeTerm(n, beta, s);
  Term t;
  t.eps = kPi + s * (beta - 2.0 * n * kPi * N);
  t.at_pole = std::abs(t.eps) < 1e-7;
  if (t.at_pole) return t;
  const double c = N == 0 ? cos_half : w.cos_npi * cos_half + N * w.sin_npi * sin_half;
  t.a = 2.0 * c * c;
  const double sin_x = w.sin_a * cos_b + s * w.cos_a * sin_b;  // x = (π + sβ)/(2n)
  const double cos_x = w.cos_a * cos_b - s * w.sin_a * sin_b;
  t.tan = sin_x / cos_x;
  t.cot = cos_x / sin_x;
  return t;
}

UtdCoefficientAt::UtdCoefficientAt(const UtdGeometry& g, const UtdWedgeAngles& w) : n_(g.n) {
  const double beta_minus = g.phi_receiver - g.phi_source;
  const double beta_plus = g.phi_receiver + g.phi_source;
  std::array<Term, 4>::iterator out = terms_.begin();
  for (double beta : {beta_minus, beta_plus}) {
    const double sin_b = std::sin(beta / (2.0 * g.n)), cos_b = std::cos(beta / (2.0 * g.n));
    const double sin_half = std::sin(0.5 * beta), cos_half = std::cos(0.5 * beta);
    *out++ = MakeTerm(w, beta, +1, sin_b, cos_b, sin_half, cos_half);
    *out++ = MakeTerm(w, beta, -1, sin_b, cos_b, sin_half, cos_half);
  }
  Finish(g);
}

UtdCoefficientAt::UtdCoefficientAt(const UtdGeometry& g) : n_(g.n) {
  const double beta_minus = g.phi_receiver - g.phi_source;
  const double beta_plus = g.phi_receiver + g.phi_source;
  terms_ = {MakeTerm(g.n, beta_minus, +1), MakeTerm(g.n, beta_minus, -1),
            MakeTerm(g.n, beta_plus, +1), MakeTerm(g.n, beta_plus, -1)};
  Finish(g);
}

void UtdCoefficientAt::Finish(const UtdGeometry& g) {
  sin_beta0_ = std::max(std::sin(g.beta0), 1e-9);
  L_ = g.s_source * g.s_receiver * sin_beta0_ * sin_beta0_ / (g.s_source + g.s_receiver);
  for (Term& t : terms_)
    if (!t.at_pole && t.a > 0) t.log10_La = std::log10(L_ * t.a);
  // −e^{−jπ/4} / √(2π) = (−1 + j) / (2√π).
  static const cd kPrefactor = cd(-1.0, 1.0) / (2.0 * std::sqrt(kPi));
  prefactor_ = kPrefactor / (2.0 * n_ * sin_beta0_);
}

cd UtdCoefficientAt::operator()(double k, bool tabulated) const {
  const double kL = k * L_;
  const cd sum = Value(terms_[0], kL, tabulated) + Value(terms_[1], kL, tabulated) +
                 Value(terms_[2], kL, tabulated) + Value(terms_[3], kL, tabulated);
  const cd prefactor =
      -std::polar(1.0, -kPi / 4.0) / (2.0 * n_ * std::sqrt(2.0 * kPi * k) * sin_beta0_);
  return prefactor * sum;
}

UtdWavenumber::UtdWavenumber(double k_in)
    : k(k_in), sqrt_k(std::sqrt(k_in)), log10_k(std::log10(k_in)) {}

cd UtdCoefficientAt::Tabulated(const UtdWavenumber& k) const {
  const double kL = k.k * L_;
  cd sum = 0.0;
  for (const Term& t : terms_) {
    if (t.at_pole) {
      sum += Value(t, kL, true);
    } else if (t.a > 0) {  // a = 0: F(0) = 0
      sum += TabulatedTransitionFunction(kL * t.a, k.log10_k + t.log10_La) * t.cot;
    }
  }
  return prefactor_ / k.sqrt_k * sum;
}

cd UtdCoefficient(const UtdGeometry& g, double k, bool tabulated) {
  return UtdCoefficientAt(g)(k, tabulated);
}

cd UtdDiffractedPressure(const UtdGeometry& g, double k) {
  const double sp = g.s_source, s = g.s_receiver;
  return std::polar(1.0 / sp, -k * sp) * UtdCoefficient(g, k) * std::sqrt(sp / (s * (s + sp))) *
         std::polar(1.0, -k * s);
}

}  // namespace diffloc
