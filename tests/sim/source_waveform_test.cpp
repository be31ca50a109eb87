// Source waveforms: the clap is calibrated, silent between bursts and peaks at 2 kHz; speech has
// a male pitch and pauses.
#include "sim/source_waveform.h"

#include <gtest/gtest.h>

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

TEST(SourceWaveform, SpeechHasAMalePitchAndPauses) {
  SignalClass speech;
  ASSERT_TRUE(FindSignalClass("speech_male", &speech));
  const Activity activity(SignalKind::kSpeechMale, 6.0, ActivityOptions{}, 2);
  const std::vector<double> x = SpeechWaveform(activity, speech, 6.0, kFs, 2);
  // Pitch from the autocorrelation of 100 ms in the middle of the first spurt.
  const auto [a, b] = activity.intervals().front();
  const std::size_t mid = static_cast<std::size_t>((a + b) / 2 * kFs), len = 1600;
  double best = -1;
  int best_lag = 0;
  for (int lag = static_cast<int>(kFs / 400); lag <= static_cast<int>(kFs / 60); ++lag) {
    double r = 0;
    for (std::size_t i = mid; i < mid + len; ++i) r += x[i] * x[i + lag];
    if (r > best) best = r, best_lag = lag;
  }
  const double f0 = kFs / best_lag;
  EXPECT_GT(f0, 85);
  EXPECT_LT(f0, 135);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!activity.Active(i / kFs)) {
      ASSERT_EQ(x[i], 0.0) << i / kFs;
    }
  }
}

}  // namespace
}  // namespace diffloc
