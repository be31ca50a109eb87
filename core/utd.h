// diffloc: Uniform Theory of Diffraction for an acoustically rigid wedge (DESIGN §6.2).
//
// Kouyoumjian & Pathak, "A uniform geometrical theory of diffraction for an edge in a perfectly
// conducting surface", Proc. IEEE 62(11), 1974, with the hard (Neumann) boundary condition, as
// used for sound by Tsingos, Funkhouser, Ngan & Carlbom, "Modeling acoustics in virtual
// environments using the uniform theory of diffraction", SIGGRAPH 2001. Time convention e^{jωt}:
// a free-field wave is e^{−jkr}/r.
#pragma once

#include <array>
#include <complex>

namespace diffloc {

// The transition function F(X) = 2j√X e^{jX} ∫_{√X}^∞ e^{−jτ²} dτ for X ≥ 0. F(0) = 0 and
// F → 1 as X → ∞. Power series below X = 4, Laplace's continued fraction for erfc above; both
// accurate to about 1e-14.
std::complex<double> TransitionFunction(double X);

// F(X) from a table of TransitionFunction built once (log-spaced in X, 64 points per decade from
// 1e-6 to 1e6, interpolated linearly in log X; the limits outside), relative error below 1e-4
// (tested). For the localizer's forward scoring, which calls it for every particle; the
// simulator uses the exact function.
std::complex<double> TabulatedTransitionFunction(double X);
// The same, given log10 X as well (a caller that has it spares the logarithm).
std::complex<double> TabulatedTransitionFunction(double X, double log10_X);

// Geometry of one diffraction in the wedge's frame (core/wedge.h): azimuths from face 1.
struct UtdGeometry {
  double n = 1.5;           // exterior angle / π, in (1, 2]
  double phi_source = 0;    // φ′ ∈ [0, nπ], azimuth of the incident direction's origin
  double phi_receiver = 0;  // φ ∈ [0, nπ]
  double beta0 = 1.5707963267948966;  // angle between the incident ray and the edge, (0, π)
  double s_source = 1;                // s′: (unfolded) distance from the source to the edge
  double s_receiver = 1;              // s: distance from the edge to the receiver
};

// The diffraction coefficient D of DESIGN §6.2 at wavenumber k: all four cotangent terms added
// (rigid wedge). Where a cotangent's pole meets F → 0 (at a shadow or reflection boundary) the
// product is replaced by its limit, so D is finite everywhere and jumps at a boundary by
// exactly what makes the total field continuous.
// `tabulated`: F from TabulatedTransitionFunction.
std::complex<double> UtdCoefficient(const UtdGeometry& g, double k, bool tabulated = false);

// A wavenumber k with what the tabulated coefficient reads of it, computed once per band.
struct UtdWavenumber {
  explicit UtdWavenumber(double k);
  double k, sqrt_k, log10_k;
};

// What the fast constructor below reads of a wedge, computed once per wedge: the sines and
// cosines of π/(2n) and of nπ.
struct UtdWedgeAngles {
  explicit UtdWedgeAngles(double n);
  double n, sin_a, cos_a, sin_npi, cos_npi;
};

// D of one geometry at many wavenumbers: the parts that do not depend on k (the four terms'
// cotangents, arguments a^±(β) and poles, L) computed once. Gives exactly UtdCoefficient's values.
class UtdCoefficientAt {
 public:
  explicit UtdCoefficientAt(const UtdGeometry& g);
  // For Tabulated: the cotangents and arguments from angle sums with the wedge's angles (`w`, of
  // g.n), four sincos instead of four tan and four cos. They agree with the constructor above's
  // to rounding, but within about 1e-9 relative next to a shadow or reflection boundary (where a
  // sum cancels), far inside the table's 1e-4.
  UtdCoefficientAt(const UtdGeometry& g, const UtdWedgeAngles& w);
  std::complex<double> operator()(double k, bool tabulated = false) const;
  // operator()(k.k, true) to rounding, with neither a logarithm nor a square root per call: the
  // forward scoring's levels, for every particle (log10 X = log10 k + log10(L a^±)).
  std::complex<double> Tabulated(const UtdWavenumber& k) const;

 private:
  struct Term {
    bool at_pole = false;
    double eps = 0, a = 0, tan = 1;
    double log10_La = 0;  // log10(L a^±), for Tabulated
    double cot = 1;       // 1 / tan, for Tabulated
  };
  static Term MakeTerm(double n, double beta, int s);
  // MakeTerm from the wedge's angles, sin and cos of β/(2n), and of β/2.
  static Term MakeTerm(const UtdWedgeAngles& w, double beta, int s, double sin_b, double cos_b,
                       double sin_half, double cos_half);
  void Finish(const UtdGeometry& g);  // log10(L a^±) and the prefactor, once the terms are made
  std::complex<double> Value(const Term& t, double kL, bool tabulated) const;
  double n_, sin_beta0_, L_;
  std::complex<double> prefactor_;  // −e^{−jπ/4} / (2n √(2π) sin β₀): D's prefactor but for 1/√k
  std::array<Term, 4> terms_;
};

// The diffracted pressure of a unit point source (free field e^{−jkr}/r):
// (e^{−jks′}/s′) · D · √(s′/(s(s + s′))) · e^{−jks}.
std::complex<double> UtdDiffractedPressure(const UtdGeometry& g, double k);

}  // namespace diffloc
