// What the array records: a static scene is an exact convolution, moving responses crossfade
// without clicks, and the sensor noise has its level with equal energy per octave.
#include "sim/array_signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "sim/impulse_response.h"
#include "sim/mic_array.h"
#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::BandPart;
using testing::kFs;

TEST(ArraySignals, StaticSceneIsAnExactConvolution) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  std::vector<double> source(9000, 0.0);
  for (std::size_t i = 1000; i < 6000; ++i) source[i] = gauss(rng);
  auto ir = std::make_shared<ArrayImpulseResponse>();
  ir->lead = 5;
  ir->mics.assign(2, std::vector<double>(300, 0.0));
  for (int m = 0; m < 2; ++m)
    for (int i = 0; i < 300; ++i) ir->mics[m][i] = gauss(rng) * std::exp(-i / 50.0);
  int calls = 0;
  const Channels out = RenderArraySignals(source, kFs, 2, 0.05, [&](double) {
    ++calls;
    return ir;
  });
  for (int m = 0; m < 2; ++m)
    for (std::size_t n = 0; n < source.size(); n += 37) {
      double direct = 0;
      for (int i = 0; i < 300; ++i) {
        const long long j = static_cast<long long>(n) - (i - ir->lead);
        if (j >= 0 && j < static_cast<long long>(source.size())) {
          direct += ir->mics[m][i] * source[j];
        }
      }
      ASSERT_NEAR(out[m][n], direct, 1e-9) << m << " " << n;
    }
  // Only blocks that overlap the sound were asked for: 5000 samples = 6.25 blocks of 800.
  EXPECT_LE(calls, 9);
  EXPECT_GE(calls, 7);
}

// A response split into a part that changes per block and a stationary part convolved once
// renders what the two together render per block, on a moving scene's blocks.
TEST(ArraySignals, StationaryPartRendersAsIfAddedToEveryResponse) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  std::vector<double> source(20000, 0.0);
  for (std::size_t i = 500; i < 4000; ++i) source[i] = gauss(rng);
  for (std::size_t i = 12000; i < 12100; ++i) source[i] = gauss(rng);
  const auto random_response = [&](int lead, int length, double decay) {
    auto ir = std::make_shared<ArrayImpulseResponse>();
    ir->lead = lead;
    ir->mics.assign(3, std::vector<double>(length, 0.0));
    for (auto& h : ir->mics)
      for (int i = 0; i < length; ++i) h[i] = gauss(rng) * std::exp(-i / decay);
    return ir;
  };
  const auto a = random_response(7, 150, 30), b = random_response(7, 90, 20);
  const auto tail = random_response(0, 3000, 900);
  // a and b each with the tail added at the same times.
  const auto with_tail = [&](const ArrayImpulseResponse& early) {
    auto whole = std::make_shared<ArrayImpulseResponse>(early);
    for (std::size_t m = 0; m < whole->mics.size(); ++m) {
      whole->mics[m].resize(tail->length() + whole->lead, 0.0);
      for (std::size_t i = 0; i < tail->length(); ++i)
        whole->mics[m][i + whole->lead] += tail->mics[m][i];
    }
    return std::shared_ptr<const ArrayImpulseResponse>(whole);
  };
  const auto a_whole = with_tail(*a), b_whole = with_tail(*b);
  const auto pick = [](double t, auto first, auto second) { return t < 0.15 ? first : second; };
  const Channels split = RenderArraySignals(
      source, kFs, 3, 0.05, [&](double t) { return pick(t, a, b); }, tail.get());
  const Channels whole =
      RenderArraySignals(source, kFs, 3, 0.05, [&](double t) { return pick(t, a_whole, b_whole); });
  double peak = 0, worst = 0;
  for (int m = 0; m < 3; ++m)
    for (std::size_t n = 0; n < source.size(); ++n) {
      peak = std::max(peak, std::abs(whole[m][n]));
      worst = std::max(worst, std::abs(split[m][n] - whole[m][n]));
    }
  EXPECT_GT(peak, 1.0);
  EXPECT_LT(worst, 1e-10 * peak);
  // A stationary part with the wrong number of microphones is the caller's error.
  EXPECT_THROW(RenderArraySignals(
                   source, kFs, 2, 0.05, [&](double t) { return pick(t, a, b); }, tail.get()),
               std::invalid_argument);
}

// Pure delays d1 then d2 (emission blocks switch at 0.1 s) on a sine: the crossfade never
// overshoots and never jumps.
TEST(ArraySignals, MovingResponsesCrossfadeWithoutClicks) {
  const double fs = 16000, f = 500;
  std::vector<double> x(8000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * std::numbers::pi * f * i / fs);
  auto delay = [](int d) {
    auto ir = std::make_shared<ArrayImpulseResponse>();
    ir->mics.assign(1, std::vector<double>(d + 1, 0.0));
    ir->mics[0][d] = 1.0;
    return std::shared_ptr<const ArrayImpulseResponse>(ir);
  };
  const auto a = delay(10), b = delay(23);
  const Channels y = RenderArraySignals(x, fs, 1, 0.05, [&](double t) { return t < 0.1 ? a : b; });
  double jump = 0, peak = 0;
  for (std::size_t i = 100; i + 1 < x.size(); ++i) {
    jump = std::max(jump, std::abs(y[0][i + 1] - y[0][i]));
    peak = std::max(peak, std::abs(y[0][i]));
  }
  EXPECT_LE(peak, 1.0 + 1e-9);
  EXPECT_LE(jump, 2 * std::numbers::pi * f / fs * 1.05);  // a sine's own largest step
  EXPECT_NEAR(y[0][200], x[190], 1e-9);                   // before: delay 10 exactly
  EXPECT_NEAR(y[0][4000], x[3977], 1e-9);                 // after: delay 23 exactly
}

TEST(SensorNoise, LevelAndEqualEnergyPerOctave) {
  Channels c(2, std::vector<double>(32000, 0.0));
  AddSensorNoise(35.0, kFs, 9, &c);
  for (const auto& ch : c) {
    double e = 0;
    for (double v : ch) e += v * v;
    EXPECT_NEAR(10 * std::log10(e / ch.size() / (20e-6 * 20e-6)), 35.0, 0.01);
  }
  BandArray band{};
  for (int b = 1; b < kNumBands - 1; ++b)
    for (double v : BandPart(c[0], b, kFs)) band[b] += v * v;
  for (int b = 2; b < kNumBands - 1; ++b) EXPECT_NEAR(10 * std::log10(band[b] / band[1]), 0.0, 1.0);
  EXPECT_NE(c[0], c[1]);
}

}  // namespace
}  // namespace diffloc
