#include "sim/short_time_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "signal_test_util.h"
#include "sim/onset_front_end.h"

namespace diffloc {
namespace {

using testing::kFs;

std::vector<double> Sine(double f_hz, double amplitude, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = amplitude * std::sin(2 * std::numbers::pi * f_hz * i / kFs);
  return x;
}

TEST(ShortTimeEnergy, OctavesTileTheBandAndAShortLastOneJoinsTheOneBelow) {
  const auto five = OctaveBands(300, 7000);
  ASSERT_EQ(five.size(), 5u);
  EXPECT_DOUBLE_EQ(five[0].first, 300);
  EXPECT_DOUBLE_EQ(five[3].second, 4800);
  EXPECT_DOUBLE_EQ(five[4].first, 4800);
  EXPECT_DOUBLE_EQ(five[4].second, 7000);
  const auto joined = OctaveBands(300, 700);  // 600–700 is under half an octave
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_DOUBLE_EQ(joined[0].second, 700);
  EXPECT_TRUE(OctaveBands(0, 7000).empty());  // no octave starts at 0 Hz (nor loops for ever)
  EXPECT_TRUE(OctaveBands(7000, 300).empty());
}

// The octaves need a positive lower edge below the Nyquist frequency: a clear error, not a hang or
// a band-pass centred above it (a band reaching past Nyquist is cut below it: the test above).
TEST(ShortTimeEnergy, TheOctavesRefuseBandsTheyCannotFilter) {
  OnsetOptions options;
  options.min_frequency_hz = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("octave_bands"), std::string::npos) << why;
  options.octave_bands = false;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  options.octave_bands = true;
  options.min_frequency_hz = 7500;
  options.max_frequency_hz = 9000;
  EXPECT_THROW(OnsetFrontEnd(MicArray::Cube(0.3), kFs, options, SrpPhatOptions{}), InputError);
}

// A sine at an octave's centre passes at 0 dB (E = A²/2 per sample); one two octaves above it is
// at least 20 dB down. With stride 2 the middle microphone, three times as loud, is not heard.
TEST(ShortTimeEnergy, TheBandPassKeepsItsCentreAndDropsTwoOctavesAway) {
  const std::size_t n = 16000;
  const double lo = 1000, hi = 2000, centre = std::sqrt(lo * hi);
  for (double f : {centre, 4 * centre}) {
    Channels channels = {Sine(f, 1.0, n), Sine(centre, 3.0, n), Sine(f, 1.0, n)};
    const std::vector<double> e = BandShortTimeEnergy(channels, 2, kFs, lo, hi, 320, 320);
    ASSERT_FALSE(e.empty());
    const double settled = e.back() / 320;  // per sample, long after the filters' start
    if (f == centre) {
      EXPECT_NEAR(settled, 0.5, 0.01);
    } else {
      EXPECT_LT(settled, 0.5 * 0.01);
    }
  }
  // The whole band's energy: the mean over the microphones of Σ x² in each window.
  Channels flat = {std::vector<double>(100, 1.0), std::vector<double>(100, 2.0)};
  EXPECT_DOUBLE_EQ(ShortTimeEnergy(flat, 10, 10).front(), (10 * 1.0 + 10 * 4.0) / 2);
}

// A held low sound, then a high one 10 dB weaker: the whole band's energy rises by less than
// 1 dB and its detector stays silent; the 2.4–4.8 kHz octave rises by far more than rise_db, and
// the octave detector finds the onset within 2 ms.
TEST(ShortTimeEnergy, AnOnsetInOneOctaveUnderAHeldSoundInAnother) {
  const std::size_t n = 16000;
  const std::size_t onset = 8000;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const std::vector<double> low = Sine(400, 1.0, n);
  std::vector<double> high = Sine(3400, std::pow(10.0, -10.0 / 20), n);
  for (std::size_t i = 0; i < onset; ++i) high[i] = 0;
  Channels channels(8, std::vector<double>(n));
  for (auto& x : channels)
    for (std::size_t i = 0; i < n; ++i) x[i] = low[i] + high[i] + noise(rng);
  const MicArray array = MicArray::Cube(0.3);
  OnsetOptions options;
  options.octave_bands = false;
  EXPECT_TRUE(OnsetFrontEnd(array, kFs, options, SrpPhatOptions{}).DetectOnsets(channels).empty());
  options.octave_bands = true;
  for (double top : {7000.0, 16000.0}) {  // past Nyquist: the octaves stop below it
    options.max_frequency_hz = top;
    const std::vector<Onset> found =
        OnsetFrontEnd(array, kFs, options, SrpPhatOptions{}).DetectOnsets(channels);
    ASSERT_EQ(found.size(), 1u) << top;
    EXPECT_NEAR(static_cast<double>(found[0].sample), static_cast<double>(onset), 0.002 * kFs)
        << top;
  }
}

}  // namespace
}  // namespace diffloc
