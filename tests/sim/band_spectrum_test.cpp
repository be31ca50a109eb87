// Octave bands: the crossovers sum to one and interpolation hits the band centres.
#include "sim/band_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

namespace diffloc {
namespace {

TEST(BandSpectrum, CrossoversSumToOneAndInterpolationHitsTheCentres) {
  for (double f = 1; f < 20000; f *= 1.013) {
    double s = 0;
    for (int b = 0; b < kNumBands; ++b) s += std::pow(BandWeight(b, f), 2);
    EXPECT_NEAR(s, 1.0, 1e-12) << f;
  }
  BandArray v = {1, 2, 3, 4, 5, 6, 7, 8};
  for (int b = 0; b < kNumBands; ++b)
    EXPECT_NEAR(InterpolateBands(v, kBandCentresHz[b]), v[b], 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 20), 1, 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 12000), 8, 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 1000 * std::sqrt(2.0)), 5.5, 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 1000 * std::pow(2.0, 0.3)), 5.0, 1e-12);  // the plateau
  EXPECT_NEAR(LinearInterpolateBands(v, 1000 * std::pow(2.0, 0.3)), 5.3, 1e-12);
}

}  // namespace
}  // namespace diffloc
