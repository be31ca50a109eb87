// Helpers shared by the signal-level tests (tests/sim): a loss-free path, angles between
// directions, the band part of a signal as the simulator splits bands, and plane waves at the
// cube array (the onset tests' two arrivals).
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "core/bands.h"
#include "core/mesh.h"
#include "core/propagation_paths.h"
#include "sim/array_signal.h"
#include "sim/band_spectrum.h"
#include "sim/fft.h"
#include "sim/mic_array.h"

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

// Adds `pulse` as a plane wave from direction `from` (array frame), its centre reaching the
// array's centre at sample `at`: each microphone gets it delayed by −p·u/c (fractional delays
// as phase shifts in one long transform, band-limited below 7 kHz).
inline void AddPlaneWave(const std::vector<double>& pulse, const Vec3& from, double at, double gain,
                         const MicArray& array, Channels* channels) {
  const int n = static_cast<int>(channels->front().size());
  RealFft fft(RealFft::NextPowerOfTwo(2 * n));
  std::vector<std::complex<double>> X;
  fft.Forward(pulse, &X);
  for (int m = 0; m < array.size(); ++m) {
    const double delay = at - array.positions[m].dot(from.normalized()) / 343.0 * kFs;
    std::vector<std::complex<double>> Y(X.size());
    for (int k = 0; k < fft.bins(); ++k) {
      // Band-limited below 7 kHz with a cosine taper from 6 kHz, as a microphone's anti-aliasing
      // filter would: a fractional delay of a full-band pulse rings for milliseconds before it.
      const double f = k * kFs / fft.size();
      const double taper =
          f < 6000 ? 1.0
                   : (f > 7000 ? 0.0 : 0.5 + 0.5 * std::cos(std::numbers::pi * (f - 6000) / 1000));
      Y[k] = X[k] * std::polar(gain * taper, -2 * std::numbers::pi * k * delay / fft.size());
    }
    std::vector<double> y;
    fft.Inverse(Y, &y);
    for (int i = 0; i < n; ++i) (*channels)[m][i] += y[i];
  }
}

struct TwoArrivals {
  MicArray array = MicArray::Cube(0.3);
  Vec3 a = Vec3(0.3, 0.9, 0.2).normalized();   // the weak, first sound (round an edge)
  Vec3 b = Vec3(-0.2, 0.5, 0.8).normalized();  // 4 ms later, 16 dB stronger (the ceiling)
  Channels channels;
  double onset = 8000;  // samples: A arrives at 0.5 s
};

// A clap (20 ms of white noise, 1 ms cosine ramps) from A, the same clap 4 ms later and 16 dB
// stronger from B, in light independent noise 40 dB below A.
inline TwoArrivals MakeTwoArrivals(std::uint64_t seed) {
  TwoArrivals t;
  const int n = 16000;
  t.channels.assign(t.array.size(), std::vector<double>(n, 0.0));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> clap(320);
  for (std::size_t i = 0; i < clap.size(); ++i) {
    const double ramp = std::min({1.0, i / 16.0, (clap.size() - i) / 16.0});
    clap[i] = ramp * g(rng);
  }
  AddPlaneWave(clap, t.a, t.onset, 1.0, t.array, &t.channels);
  AddPlaneWave(clap, t.b, t.onset + 0.004 * kFs, std::pow(10.0, 16.0 / 20), t.array, &t.channels);
  for (auto& c : t.channels)
    for (double& v : c) v += 0.01 * g(rng);
  return t;
}

// A voiced syllable (issue 24's known answer): harmonics of `pitch_hz` up to 7 kHz, each weighted
// by three formant resonances (/a/ of a male voice: 700, 1220, 2600 Hz, bandwidths 130, 70, 160
// Hz), random phases, a `attack_ms` raised-cosine attack, held, then a 20 ms release; `length_ms`
// long, unit peak.
inline std::vector<double> VoicedSyllable(std::uint64_t seed, double pitch_hz = 120,
                                          double attack_ms = 15, double length_ms = 150) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2 * std::numbers::pi);
  const int n = static_cast<int>(length_ms * 1e-3 * kFs);
  std::vector<double> x(n, 0.0);
  constexpr double kFormants[3][2] = {{700, 130}, {1220, 70}, {2600, 160}};
  for (double f = pitch_hz; f < 7000; f += pitch_hz) {
    double a = 0;  // the three resonances' magnitudes, summed
    for (const auto& [centre, bandwidth] : kFormants)
      a += 1.0 / std::sqrt(1.0 + std::pow((f - centre) / (0.5 * bandwidth), 2));
    const double p = phase(rng);
    for (int i = 0; i < n; ++i) x[i] += a * std::cos(2 * std::numbers::pi * f * i / kFs + p);
  }
  const int attack = static_cast<int>(attack_ms * 1e-3 * kFs),
            release = static_cast<int>(0.02 * kFs);
  double peak = 0;
  for (int i = 0; i < n; ++i) {
    double envelope = 1.0;
    if (i < attack) envelope = 0.5 - 0.5 * std::cos(std::numbers::pi * i / attack);
    if (i > n - release) envelope = 0.5 - 0.5 * std::cos(std::numbers::pi * (n - i) / release);
    x[i] *= envelope;
    peak = std::max(peak, std::abs(x[i]));
  }
  for (double& v : x) v /= peak;
  return x;
}

}  // namespace diffloc::testing
