#include "sim/band_spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diffloc {
namespace {

// Position of f on the band axis: b + x with x in [0, 1) the fraction, in log2(f), of the way
// from centre b to centre b + 1; clamped to [0, kNumBands − 1].
double BandCoordinate(double f_hz) {
  if (!(f_hz > kBandCentresHz[0])) return 0.0;
  if (f_hz >= kBandCentresHz[kNumBands - 1]) return kNumBands - 1;
  int b = 0;
  while (f_hz >= kBandCentresHz[b + 1]) ++b;
  return b +
         std::log2(f_hz / kBandCentresHz[b]) / std::log2(kBandCentresHz[b + 1] / kBandCentresHz[b]);
}

}  // namespace

BandPosition LocateBand(double f_hz) {
  const double u = BandCoordinate(f_hz);
  BandPosition at;
  at.lower = std::min(static_cast<int>(u), kNumBands - 2);
  at.linear = u - at.lower;
  const double x = at.linear;
  if (x <= 0.5 - kBandCrossover) {
    at.crossfade = 0.0;
  } else if (x >= 0.5 + kBandCrossover) {
    at.crossfade = 1.0;
  } else {
    at.crossfade =
        0.5 - 0.5 * std::cos(std::numbers::pi * (x - 0.5 + kBandCrossover) / (2 * kBandCrossover));
  }
  return at;
}

double InterpolateBands(const BandArray& at_centres, const BandPosition& at) {
  // The plateaux return the centre's value itself (no rounding), as callers rely on.
  if (at.crossfade == 0.0) return at_centres[at.lower];
  if (at.crossfade == 1.0) return at_centres[at.lower + 1];
  return (1.0 - at.crossfade) * at_centres[at.lower] + at.crossfade * at_centres[at.lower + 1];
}

double LinearInterpolateBands(const BandArray& at_centres, const BandPosition& at) {
  return (1.0 - at.linear) * at_centres[at.lower] + at.linear * at_centres[at.lower + 1];
}

double InterpolateBands(const BandArray& at_centres, double f_hz) {
  return InterpolateBands(at_centres, LocateBand(f_hz));
}

double LinearInterpolateBands(const BandArray& at_centres, double f_hz) {
  return LinearInterpolateBands(at_centres, LocateBand(f_hz));
}

double BandWeight(int band, const BandPosition& at) {
  // lower + linear is BandCoordinate's value exactly (linear = u − lower, with no rounding).
  const double d = (at.lower + at.linear) - band;
  if (d <= -1.0 || d >= 1.0) return 0.0;
  // At the clamped ends the band owns everything beyond its centre.
  if ((band == 0 && d <= 0) || (band == kNumBands - 1 && d >= 0)) return 1.0;
  return std::cos(0.5 * std::numbers::pi * std::abs(d));
}

double BandWeight(int band, double f_hz) { return BandWeight(band, LocateBand(f_hz)); }

}  // namespace diffloc
