// Known answers of the onset front end (DESIGN §6.5, issue 11): a weak arrival followed 4 ms later
// by a 16 dB stronger one is heard first in short frames and lost in an ordinary 32 ms frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "core/error.h"
#include "sim/fft.h"
#include "sim/mic_array.h"
#include "sim/onset_front_end.h"
#include "sim/srp_phat.h"
#include "tests/sim/signal_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::AngleDeg;
using testing::kFs;
using testing::MakeTwoArrivals;
using testing::TwoArrivals;

// What was heard, for the log: each arrival's delay, E and angles from A and B.
void PrintOnset(std::uint64_t seed, const Onset& o, const TwoArrivals& t) {
  std::printf("seed %d: onset %lld detected %lld floor %.3f threshold %.3f:",
              static_cast<int>(seed), o.sample, o.detected, o.noise_floor, o.threshold);
  for (const ObservedDirection& a : o.arrivals)
    std::printf(" [%.1f ms E %.2f A %.0f° B %.0f°]", *a.delay_ms, a.energy,
                AngleDeg(a.direction, t.a), AngleDeg(a.direction, t.b));
  std::printf("\n");
}

// The onsets the front end finds in t's channels under `options`, each printed for the log.
std::vector<Onset> HeardOnsets(const TwoArrivals& t, const OnsetOptions& options,
                               std::uint64_t seed) {
  OnsetFrontEnd front_end(t.array, kFs, options, SrpPhatOptions{});
  const std::vector<Onset> onsets = front_end.Process(t.channels);
  for (const Onset& o : onsets) PrintOnset(seed, o, t);
  return onsets;
}

// Both arrival timings: on the samples (the default) and DESIGN's frame times.
TEST(OnsetFrontEnd, WeakFirstArrivalLeadsAndTheDelayIsMeasured) {
  for (const bool beam_timing : {true, false})
    for (std::uint64_t seed : {1, 2, 3}) {
      SCOPED_TRACE(beam_timing ? "beam timing" : "frame times");
      const TwoArrivals t = MakeTwoArrivals(seed);
      OnsetOptions options;
      options.beam_timing = beam_timing;
      const std::vector<Onset> onsets = HeardOnsets(t, options, seed);
      ASSERT_EQ(onsets.size(), 1u) << "seed " << seed;
      const Onset& o = onsets.front();
      EXPECT_NEAR(o.sample, t.onset, 0.002 * kFs) << "seed " << seed;
      ASSERT_GE(o.arrivals.size(), 2u) << "seed " << seed;
      EXPECT_LT(AngleDeg(o.arrivals[0].direction, t.a), 3.0) << "seed " << seed;
      EXPECT_LT(AngleDeg(o.arrivals[1].direction, t.b), 3.0) << "seed " << seed;
      ASSERT_TRUE(o.arrivals[0].delay_ms && o.arrivals[1].delay_ms);
      EXPECT_EQ(*o.arrivals[0].delay_ms, 0.0);
      EXPECT_NEAR(*o.arrivals[1].delay_ms, 4.0, 0.5) << "seed " << seed;
      // As an ODAS object: one, at the onset's hop, flagged, with both arrivals.
      const std::vector<OdasFrame> frames = OnsetFrontEnd::ToFrames(onsets, 128);
      ASSERT_EQ(frames.size(), 1u);
      EXPECT_TRUE(frames[0].onset);
      EXPECT_EQ(frames[0].time_stamp, o.sample / 128);
    }
}

// frontend.onset.grid_level 0 (the default) scans the short frames on the ordinary frames' grid;
// a level of its own overrides it. Level 2 (162 points, about 17° apart) on both sides.
TEST(OnsetFrontEnd, TheShortFramesFollowTheOrdinaryGridUnlessGivenTheirOwn) {
  const TwoArrivals t = MakeTwoArrivals(1);
  SrpPhatOptions coarse;
  coarse.grid_level = 2;
  OnsetOptions own;
  own.grid_level = 2;
  const auto heard = [&](const OnsetOptions& o, const SrpPhatOptions& base) {
    OnsetFrontEnd front_end(t.array, kFs, o, base);
    std::vector<Vec3> out;
    for (const Onset& onset : front_end.Process(t.channels))
      for (const ObservedDirection& a : onset.arrivals) out.push_back(a.direction);
    return out;
  };
  const std::vector<Vec3> inherited = heard(OnsetOptions{}, coarse);
  ASSERT_FALSE(inherited.empty());
  EXPECT_EQ(inherited, heard(own, SrpPhatOptions{}));
  // The grid matters here (else the equality above would prove nothing): level 4 hears otherwise.
  EXPECT_NE(inherited, heard(OnsetOptions{}, SrpPhatOptions{}));
}

// Issue 24's known answer: a voiced syllable (120 Hz, three formants, 15 ms attack) from A, then
// 4 ms later the same 12 dB stronger from B (a talker round an edge, then off the ceiling): A first
// within 5°, B second, 4 ± 1 ms later — with persist_frames 2 (a noise peak in the first frames of
// the slow attack came first otherwise) and beam_lag (the edges of a slow attack come 1–3 ms
// late), neither of them the default (docs/decisions/2026-12-18-onset-persistence.md; with the
// defaults seeds 1 and 2 fail).
TEST(OnsetFrontEnd, AVoicedSyllableRoundAnEdgeThenOffTheCeiling) {
  for (std::uint64_t seed : {1, 2, 3}) {
    TwoArrivals t;
    t.channels.assign(t.array.size(), std::vector<double>(16000, 0.0));
    const std::vector<double> syllable = testing::VoicedSyllable(seed);
    testing::AddPlaneWave(syllable, t.a, t.onset, 1.0, t.array, &t.channels);
    testing::AddPlaneWave(syllable, t.b, t.onset + 0.004 * kFs, std::pow(10.0, 12.0 / 20), t.array,
                          &t.channels);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 0.003);  // about 40 dB below A's held level
    for (auto& c : t.channels)
      for (double& v : c) v += g(rng);
    OnsetOptions options;
    options.persist_frames = 2;
    options.beam_lag = true;
    const std::vector<Onset> onsets = HeardOnsets(t, options, seed);
    ASSERT_EQ(onsets.size(), 1u) << "seed " << seed;
    const Onset& o = onsets.front();
    ASSERT_GE(o.arrivals.size(), 2u) << "seed " << seed;
    EXPECT_LT(AngleDeg(o.arrivals[0].direction, t.a), 5.0) << "seed " << seed;
    EXPECT_LT(AngleDeg(o.arrivals[1].direction, t.b), 5.0) << "seed " << seed;
    EXPECT_NEAR(*o.arrivals[1].delay_ms - *o.arrivals[0].delay_ms, 4.0, 1.0) << "seed " << seed;
  }
}

TEST(OnsetFrontEnd, AnOrdinaryFrameHearsTheStrongSecondArrivalFirst) {
  const TwoArrivals t = MakeTwoArrivals(1);
  SrpPhat srp(t.array, kFs, SrpPhatOptions{});
  // The first 512-sample hop frame that holds both claps whole.
  const long long h = static_cast<long long>((t.onset + 0.004 * kFs + 320) / 128) + 1;
  const std::vector<ObservedDirection> d = srp.Hop(t.channels, h);
  ASSERT_FALSE(d.empty());
  EXPECT_LT(AngleDeg(d.front().direction, t.b), 3.0);
  EXPECT_GT(AngleDeg(d.front().direction, t.a), 20.0);
}

// Issue 11's known answers: noise alone gives no onset in 30 s; a tone switched on in it (and
// held to the end) gives one, where it starts.
TEST(OnsetFrontEnd, ThirtySecondsOfNoiseHaveNoOnsetAndAHeldToneHasOne) {
  const MicArray array = MicArray::Cube(0.3);
  const int n = static_cast<int>(30 * kFs);
  Channels channels(array.size(), std::vector<double>(n, 0.0));
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 0.01);
  for (auto& c : channels)
    for (double& v : c) v = g(rng);
  OnsetOptions options;
  OnsetFrontEnd front_end(array, kFs, options, SrpPhatOptions{});
  EXPECT_TRUE(front_end.Process(channels).empty());
  // A 1 kHz tone 30 dB over the noise from 12.5 s on, reaching every microphone at once.
  const long long on = static_cast<long long>(12.5 * kFs);
  for (auto& c : channels)
    for (long long i = on; i < n; ++i)
      c[i] += 0.3 * std::sqrt(2.0) * std::sin(2 * std::numbers::pi * 1000 * (i - on) / kFs);
  const std::vector<Onset> onsets = front_end.Process(channels);
  ASSERT_EQ(onsets.size(), 1u);
  EXPECT_NEAR(onsets.front().sample, on, 0.003 * kFs);
}

TEST(OnsetFrontEnd, BadOptionsNameTheKey) {
  MicArray array = MicArray::Cube(0.3);
  OnsetOptions options;
  options.frame = 32;  // shorter than twice the cube's 24-sample diagonal delay
  try {
    OnsetFrontEnd bad(array, kFs, options, SrpPhatOptions{});
    FAIL() << "a too short frame was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("onset.frame"), std::string::npos) << e.what();
  }
  options.frame = 64;
  options.rise_db = -1;
  EXPECT_THROW(OnsetFrontEnd(array, kFs, options, SrpPhatOptions{}), InputError);
}

TEST(OnsetFrontEnd, DefaultOptionsAreValidAndMessagesNameTheKeyAndValue) {
  testing::ExpectValidDefaultsAndMessage<OnsetOptions>([](auto& o) { o.backtrack_db = 20; },
                                                       "backtrack_db = 20: must be in [0, 10]");
}

}  // namespace
}  // namespace diffloc
