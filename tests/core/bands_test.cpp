// The simulator's octave bands and the speed of sound (sim/bands.h, DESIGN §3).
#include "core/bands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace diffloc {
namespace {

TEST(Bands, OctaveCentresSpeedOfSoundAndWavenumber) {
  for (int b = 1; b < kNumBands; ++b)
    EXPECT_NEAR(kBandCentresHz[b] / kBandCentresHz[b - 1], 2.0, 0.02) << b;  // 63 → 125 rounds
  EXPECT_NEAR(SpeedOfSound(0), 331.3, 1e-12);
  EXPECT_NEAR(SpeedOfSound(20), kDefaultSpeedOfSound, 0.5);  // 343.2 m/s
  EXPECT_GT(SpeedOfSound(30), SpeedOfSound(20));
  EXPECT_NEAR(Wavenumber(4, 343.0), 2 * std::numbers::pi * 1000 / 343.0, 1e-12);
}

}  // namespace
}  // namespace diffloc
