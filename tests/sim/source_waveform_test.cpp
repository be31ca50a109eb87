// Source waveforms: the clap is calibrated, silent between bursts and peaks at 2 kHz; speech has
// a male pitch and pauses.
#include "sim/source_waveform.h"

#include <gtest/gtest.h>

#include <tuple>

#include <algorithm>
#include <cmath>
#include <complex>

#include "sim/fft.h"
#include "sim/source_signal.h"
#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::BandPart;
using testing::kFs;

TEST(SourceWaveform, ClapIsCalibratedSilentBetweenBurstsAndPeaksAt2kHz) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const Activity activity(SignalKind::kClap, 3.0, ActivityOptions{}, 1);
  const std::vector<double> x = ClapWaveform(activity, clap, 3.0, kFs, 5);
  double active = 0, quiet = 0;
  std::size_t n_active = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (activity.Active(i / kFs)) {
      active += x[i] * x[i];
      ++n_active;
    } else {
      quiet += x[i] * x[i];
    }
  }
  EXPECT_NEAR(10 * std::log10(active / n_active / (20e-6 * 20e-6)), clap.level_db, 0.01);
  EXPECT_EQ(quiet, 0.0);
  BandArray band{};
  for (int b = 0; b < kNumBands; ++b) {
    for (double v : BandPart(x, b, kFs)) band[b] += v * v;
  }
  EXPECT_EQ(std::max_element(band.begin(), band.end()) - band.begin(), 5);  // 2 kHz
  EXPECT_EQ(x, ClapWaveform(activity, clap, 3.0, kFs, 5));
  EXPECT_NE(x, ClapWaveform(activity, clap, 3.0, kFs, 6));
}

// The pitch of the first spurt's middle 100 ms from its autocorrelation r over lags of 60–400 Hz:
// the shortest lag at a local maximum of r at 70 % of the largest or more (a 250 Hz voice's
// pulses fall on whole samples, 61 and 62 apart in turn, so two periods correlate better than one).
double PitchOfFirstSpurt(const std::vector<double>& x, const Activity& activity) {
  const auto [a, b] = activity.intervals().front();
  const std::size_t mid = static_cast<std::size_t>((a + b) / 2 * kFs), len = 1600;
  const int lo = static_cast<int>(kFs / 400), hi = static_cast<int>(kFs / 60);
  std::vector<double> r(hi + 2, 0.0);
  for (int lag = lo - 1; lag <= hi + 1; ++lag)
    for (std::size_t i = mid; i < mid + len; ++i) r[lag] += x[i] * x[i + lag];
  const double best = *std::max_element(r.begin() + lo, r.begin() + hi + 1);
  for (int lag = lo; lag <= hi; ++lag)
    if (r[lag] >= 0.7 * best && r[lag] >= r[lag - 1] && r[lag] >= r[lag + 1]) return kFs / lag;
  return 0;
}

TEST(SourceWaveform, SpeechHasAMaleOrAFemalePitchAndPauses) {
  for (const auto& [name, kind, low, high] :
       {std::tuple{"speech_male", SignalKind::kSpeechMale, 85.0, 135.0},
        std::tuple{"speech_female", SignalKind::kSpeechFemale, 195.0, 285.0}}) {
    SCOPED_TRACE(name);
    SignalClass speech;
    ASSERT_TRUE(FindSignalClass(name, &speech));
    ASSERT_EQ(speech.kind, kind);
    const Activity activity(kind, 6.0, ActivityOptions{}, 2);
    const std::vector<double> x = SpeechWaveform(activity, speech, 6.0, kFs, 2);
    const double f0 = PitchOfFirstSpurt(x, activity);
    EXPECT_GT(f0, low);
    EXPECT_LT(f0, high);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!activity.Active(i / kFs)) {
        ASSERT_EQ(x[i], 0.0) << i / kFs;
      }
    }
  }
}

}  // namespace
}  // namespace diffloc
