// SRP-PHAT (DESIGN §6.4): in free field the strongest direction is within three degrees.
#include "sim/srp_phat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>

#include "sim/array_signal.h"
#include "sim/fft.h"
#include "sim/impulse_response.h"
#include "sim/mic_array.h"
#include "sim/source_signal.h"
#include "sim/source_waveform.h"
#include "tests/sim/signal_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::AngleDeg;
using testing::DirectPath;
using testing::kFs;

// Free field, one source, no noise: the strongest direction of every active hop.
TEST(SrpPhat, FreeFieldStrongestDirectionWithinThreeDegrees) {
  const MicArray array = MicArray::Cube(0.3);
  SrpPhat srp(array, kFs, {});
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const double duration = 2.0;
  const Activity activity(SignalKind::kClap, duration, ActivityOptions{}, 1);
  const std::vector<double> x = ClapWaveform(activity, clap, duration, kFs, 3);
  std::vector<double> errors;
  for (double elevation : {-30.0, 0.0, 20.0, 50.0})
    for (double azimuth : {0.0, 37.0, 90.0, 155.0, 230.0, 300.0}) {
      const double el = elevation * std::numbers::pi / 180, az = azimuth * std::numbers::pi / 180;
      const Vec3 u(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const PropagationPath path = DirectPath(3.0 * u);
      auto ir = std::make_shared<ArrayImpulseResponse>(
          PathImpulseResponses({path}, array, Eigen::Quaterniond::Identity(), {}));
      const Channels ch =
          RenderArraySignals(x, kFs, array.size(), 0.05, [&](double) { return ir; });
      int hops = 0, good = 0;
      for (long long h = 0; (h + 1) * 128 <= static_cast<long long>(x.size()); ++h) {
        // Active: the frame's last hop holds sound that left the source during a burst.
        const double t = ((h + 1) * 128 - 64) / kFs - path.delay_s;
        if (!activity.Active(t)) continue;
        const auto found = srp.Hop(ch, h);
        const double e = AngleDeg(found.front().direction, u);
        errors.push_back(e);
        ++hops;
        good += e <= 3.0;
      }
      ASSERT_GT(hops, 10);
      EXPECT_GE(good, 0.95 * hops) << "azimuth " << azimuth << " elevation " << elevation;
    }
  std::sort(errors.begin(), errors.end());
  RecordProperty("median_error_deg", std::to_string(errors[errors.size() / 2]));
  RecordProperty("p95_error_deg", std::to_string(errors[errors.size() * 95 / 100]));
  std::printf(
      "free-field SRP-PHAT, 8-mic 0.3 m cube: median %.2f°, 95th %.2f°, max %.2f° over %zu hops\n",
      errors[errors.size() / 2], errors[errors.size() * 95 / 100], errors.back(), errors.size());
}

// Two equal claps at the same instant from A and B, 50° apart (the paper room's two vertical-edge
// paths on its plane of symmetry), in one short frame: PHAT gives every pair the phase of the
// mean of the two delays, so its one peak lies midway between A and B or on that point's mirror
// through the cube's x-z plane (docs/decisions/2026-12-25-on-plane-clap.md); with β = 0 the two
// arrivals' terms peak at A and at B. And one plane wave gives E near 1 whatever β (the
// normalisation).
TEST(SrpPhat, PhatMergesTwoSimultaneousArrivalsWhereBetaZeroSeparatesThem) {
  const MicArray array = MicArray::Cube(0.3);
  const Vec3 a = Vec3(0.42, 0.90, 0.14).normalized(), b = Vec3(-0.42, 0.90, 0.14).normalized();
  const Vec3 mid = (a + b).normalized(), mirror(mid.x(), -mid.y(), mid.z());
  ASSERT_NEAR(AngleDeg(a, b), 50, 1);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> clap(320);
  for (std::size_t i = 0; i < clap.size(); ++i)
    clap[i] = std::min({1.0, i / 16.0, (clap.size() - i) / 16.0}) * g(rng);
  const int n = 4096;
  const double at = 2000;
  Channels two(array.size(), std::vector<double>(n, 0.0)), one = two;
  testing::AddPlaneWave(clap, a, at, 1.0, array, &two);
  testing::AddPlaneWave(clap, b, at, 1.0, array, &two);
  testing::AddPlaneWave(clap, a, at, 1.0, array, &one);
  SrpPhatOptions o;  // the onset front end's short frames
  o.frame = 64;
  o.hop = 16;
  o.tukey_alpha = 0.5;
  o.min_frequency_hz = 300;
  o.max_frequency_hz = 7000;
  for (double beta : {1.0, 0.5, 0.0}) {
    o.phat_beta = beta;
    SrpPhat srp(array, kFs, o);
    const Vec3 single = srp.FrameEndingAt(one, static_cast<long long>(at) + 48).front().direction;
    EXPECT_LT(AngleDeg(single, a), 2.0) << "beta " << beta;
    // Near 1 (a short frame's window takes slightly different parts of the clap at each
    // microphone); without the per-pair normalisation β = 0 would be off by the signal's power.
    const double e = srp.ResponsesAt(one, static_cast<long long>(at) + 48, {a}).front();
    EXPECT_GT(e, 0.75) << "beta " << beta;
    EXPECT_LE(e, 1.0) << "beta " << beta;
  }
  int merged = 0, separated = 0, frames = 0, phat_on_one = 0;
  for (long long end = static_cast<long long>(at) + 48; end < at + 320; end += 16, ++frames) {
    o.phat_beta = 1.0;
    const Vec3 phat = SrpPhat(array, kFs, o).FrameEndingAt(two, end).front().direction;
    merged += std::min(AngleDeg(phat, mid), AngleDeg(phat, mirror)) < 2;
    phat_on_one += std::min(AngleDeg(phat, a), AngleDeg(phat, b)) < 5;
    o.phat_beta = 0.0;
    const Vec3 plain = SrpPhat(array, kFs, o).FrameEndingAt(two, end).front().direction;
    separated += std::min(AngleDeg(plain, a), AngleDeg(plain, b)) < 5;
  }
  std::printf(
      "two simultaneous arrivals, %d frames: PHAT midway or mirrored in %d, beta 0 on A or "
      "B in %d\n",
      frames, merged, separated);
  EXPECT_EQ(merged, frames);
  EXPECT_EQ(phat_on_one, 0);
  EXPECT_GE(separated, frames * 3 / 4);
}

// Issue 24's known answer: a peak's spread follows the wavelength over the aperture — a plane
// wave of noise a third of an octave wide at 2 kHz gives a narrower peak than one at 400 Hz on
// the 0.3 m cube (λ/D 0.57 against 2.9: the low one's main lobe is as wide as the array allows).
TEST(SrpPhat, APeakAtTwoKilohertzIsNarrowerThanAtFourHundredHertz) {
  const MicArray array = MicArray::Cube(0.3);
  const Vec3 from = Vec3(0.4, 0.7, 0.3).normalized();
  std::vector<double> spread;
  for (const double f : {2000.0, 400.0}) {
    // 0.1 s of white noise, band-limited in one transform to f·2^(±1/6).
    const int n = 1600;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> noise(n);
    for (double& v : noise) v = g(rng);
    RealFft fft(n * 2);
    std::vector<std::complex<double>> X;
    fft.Forward(noise, &X);
    for (int k = 0; k < fft.bins(); ++k) {
      const double fk = k * kFs / fft.size();
      if (fk < f * std::pow(2.0, -1.0 / 6) || fk > f * std::pow(2.0, 1.0 / 6)) X[k] = 0;
    }
    std::vector<double> band;
    fft.Inverse(X, &band);
    band.resize(n);
    Channels channels(array.size(), std::vector<double>(4000, 0.0));
    testing::AddPlaneWave(band, from, 1000, 1.0, array, &channels);
    SrpPhatOptions options;  // PHAT over the band the wave fills
    options.min_frequency_hz = f * std::pow(2.0, -1.0 / 6);
    options.max_frequency_hz = f * std::pow(2.0, 1.0 / 6);
    SrpPhat srp(array, kFs, options);
    const std::vector<ObservedDirection> d = srp.FrameEndingAt(channels, 2200);
    ASSERT_FALSE(d.empty());
    EXPECT_LT(AngleDeg(d.front().direction, from), f > 1000 ? 3.0 : 10.0) << f;
    ASSERT_TRUE(d.front().spread_deg) << f;
    std::printf("%.0f Hz: spread %.1f deg, E %.2f\n", f, *d.front().spread_deg, d.front().energy);
    spread.push_back(*d.front().spread_deg);
  }
  EXPECT_LT(spread[0], spread[1]);
  EXPECT_GT(spread[0], 1.0);  // not a point: the 2 kHz lobe is some degrees wide
}

// The steered response sums the correlations of the pairs that share a baseline before it reads
// them: the cube's 28 pairs have 13 baselines; 16 microphones on a 4 × 4 planar grid (12.5 cm,
// exact in binary) have 120 pairs on 24 baselines, up to 12 pairs each. The sum over pairs, read
// pair by pair (EnergyAt after Correlate), is the same to rounding — for PHAT and for β = 0.5,
// whose pairs are each normalised by their own weight — and so is the strongest peak's E.
TEST(SrpPhat, ThePairsOfOneBaselineSummedGiveThePairsSteeredResponse) {
  MicArray grid;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      grid.positions.push_back(Vec3(0.125 * i - 0.1875, 0.125 * j - 0.1875, 0));
  const Vec3 from = Vec3(0.2, -0.9, 0.4).normalized();
  for (const MicArray& array : {MicArray::Cube(0.3), grid}) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> wave(1200);
    for (double& v : wave) v = g(rng);
    Channels channels(array.size(), std::vector<double>(2000, 0.0));
    testing::AddPlaneWave(wave, from, 400, 1.0, array, &channels);
    for (auto& channel : channels)
      for (double& v : channel) v += 0.7 * g(rng);  // each microphone's own noise
    std::vector<Vec3> directions;
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    while (directions.size() < 200) {
      const Vec3 u(unit(rng), unit(rng), unit(rng));
      if (u.norm() > 0.1 && u.norm() < 1) directions.push_back(u.normalized());
    }
    directions.push_back(from);
    for (const double beta : {1.0, 0.5}) {
      SCOPED_TRACE(::testing::Message() << array.size() << " microphones, beta " << beta);
      SrpPhatOptions options;
      options.phat_beta = beta;
      SrpPhat srp(array, kFs, options);
      const std::vector<ObservedDirection> peaks = srp.FrameEndingAt(channels, 1500);
      const std::vector<double> grouped = srp.ResponsesAt(channels, 1500, directions);
      srp.Correlate(channels, 1500);
      int inside = 0;
      for (std::size_t i = 0; i < directions.size(); ++i) {
        EXPECT_NEAR(grouped[i], srp.EnergyAt(directions[i]), 1e-6) << i;
        inside += grouped[i] > 0.01 && grouped[i] < 0.99;
      }
      EXPECT_NEAR(peaks.front().energy, srp.EnergyAt(peaks.front().direction), 1e-6);
      EXPECT_GT(grouped.back(), 0.3);  // the wave's own direction stands out
      EXPECT_GT(inside, 20);           // the values compared are not clamped to 0 or 1
    }
  }
}

TEST(SrpPhat, DefaultOptionsAreValidAndMessagesNameTheKeyAndValue) {
  testing::ExpectValidDefaultsAndMessage<SrpPhatOptions>(
      [](auto& o) { o.frame = 500; }, "frame = 500: must be a power of two in [64, 8192]");
  testing::ExpectValidDefaultsAndMessage<SrpPhatOptions>([](auto& o) { o.phat_beta = 1.5; },
                                                         "phat_beta = 1.5: must be in [0, 1]");
}

}  // namespace
}  // namespace diffloc
