// diffloc: from 8 octave-band values to a continuous spectrum, and back (DESIGN §6.4).
#pragma once

#include "core/bands.h"

namespace diffloc {

// Half-width (octaves) of the crossfade around each band edge in InterpolateBands.
inline constexpr double kBandCrossover = 0.125;

// A value given at the band centres, held at the centre's value over most of its octave and
// crossfaded (raised cosine in log2 f) over ±kBandCrossover octaves around the edge between
// two bands; constant below 63 Hz and above 8 kHz. A path's magnitude (dB) follows this, so
// that the energy in each octave band [f_b/√2, f_b√2] is the path's gain at that band, even for
// the 8 kHz band that the Nyquist limit cuts in half.
double InterpolateBands(const BandArray& at_centres, double f_hz);

// The same values interpolated linearly in log2(f) between the centres (for quantities that
// change smoothly, like a path's excess phase).
double LinearInterpolateBands(const BandArray& at_centres, double f_hz);

// Where a frequency sits between the band centres, for evaluating many spectra at the same
// frequencies (one FFT grid, many paths) without the logarithm each time: `lower` is the band
// below (≤ kNumBands − 2), `linear` the fraction x ∈ [0, 1] of the way to the next centre in
// log2 f, `crossfade` InterpolateBands' weight of the upper band (0 or 1 outside the crossover).
struct BandPosition {
  int lower = 0;
  double linear = 0;
  double crossfade = 0;
};
BandPosition LocateBand(double f_hz);
// The same values as the frequency-taking forms above, bit for bit.
double InterpolateBands(const BandArray& at_centres, const BandPosition& at);
double LinearInterpolateBands(const BandArray& at_centres, const BandPosition& at);

// Crossover weight M_b(f) of band b: 1 at its centre, 0 at the neighbouring centres, with
// cos/sin crossovers in log2(f) so that Σ_b M_b(f)² = 1 at every frequency (band 0 takes
// everything below 63 Hz, band 7 everything above 8 kHz). Splitting a spectrum by M_b and
// summing the parts back restores its energy exactly.
double BandWeight(int band, double f_hz);
// The same weight at a located frequency, bit for bit.
double BandWeight(int band, const BandPosition& at);

}  // namespace diffloc
