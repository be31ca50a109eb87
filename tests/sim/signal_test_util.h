// Helpers shared by the signal-level tests (tests/sim): a loss-free path, angles between
// directions, and the band part of a signal as the simulator splits bands.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "core/mesh.h"
#include "sim/band_spectrum.h"
#include "sim/bands.h"
#include "sim/fft.h"
#include "sim/propagation_paths.h"

namespace diffloc::testing {

inline constexpr double kFs = 16000;  // the simulator's sample rate, Hz

// The angle between two directions, degrees.
inline double AngleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 /
         std::numbers::pi;
}

// A single loss-free path from `source` to the origin: 1/r spreading and the phase of its length.
inline PropagationPath DirectPath(const Vec3& source, double c = kDefaultSpeedOfSound) {
  PropagationPath p;
  p.kind = "direct";
  p.points = {source, Vec3::Zero()};
  p.length_m = source.norm();
  p.delay_s = p.length_m / c;
  p.arrival_dir = source.normalized();
  for (int b = 0; b < kNumBands; ++b)
    p.gain[b] = std::polar(1.0 / p.length_m, -Wavenumber(b, c) * p.length_m);
  return p;
}

// The band-b part of x: crossover weights M_b, as the simulator splits bands, or with
// `third_octave` only the third of an octave around the centre (where band b's own decay
// dominates: between centres the tail crossfades two bands' decays).
inline std::vector<double> BandPart(const std::vector<double>& x, int band, double fs,
                                    bool third_octave = false) {
  RealFft fft(RealFft::NextPowerOfTwo(2 * static_cast<int>(x.size())));  // no circular wrap
  std::vector<std::complex<double>> X;
  fft.Forward(x, &X);
  const double edge = std::pow(2.0, 1.0 / 6.0);
  for (int k = 0; k < fft.bins(); ++k) {
    const double f = k * fs / fft.size();
    X[k] *= third_octave ? (f >= kBandCentresHz[band] / edge && f < kBandCentresHz[band] * edge)
                         : BandWeight(band, f);
  }
  std::vector<double> y;
  fft.Inverse(X, &y);
  y.resize(x.size());
  return y;
}

}  // namespace diffloc::testing
