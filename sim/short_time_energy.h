// diffloc: the short-time energy an onset detector reads (DESIGN §6.5), over the whole band or in
// one band of frequencies.
#pragma once

#include <utility>
#include <vector>

#include "sim/array_signal.h"

namespace diffloc {

// E(k): the mean over microphones of Σ x² over the `window` samples ending at window + k·step,
// for every such window inside the recording (window, step ≥ 1).
std::vector<double> ShortTimeEnergy(const Channels& channels, long long window, long long step);

// E(k) of microphones 0, stride, 2·stride, … (stride ≥ 1) after each one's signal has passed a
// band-pass filter from lo_hz to hi_hz: two second-order sections in cascade, each of 0 dB gain
// at the band's geometric centre √(lo·hi) and bandwidth hi − lo there, run forward from rest.
// 0 < lo_hz < hi_hz < sample_rate_hz / 2.
std::vector<double> BandShortTimeEnergy(const Channels& channels, std::size_t stride,
                                        double sample_rate_hz, double lo_hz, double hi_hz,
                                        long long window, long long step);

// BandShortTimeEnergy's filters' group delay at the band's centre ω₀: 2Q/ω₀ per section, two
// sections, Q = √(lo·hi)/(hi − lo), seconds.
double BandPassGroupDelayS(double lo_hz, double hi_hz);

// Octave bands from lo_hz up, each twice the one below, the last cut at hi_hz (at least one
// band when 0 < lo_hz < hi_hz, none otherwise; a last band narrower than a half octave joins the
// one before).
std::vector<std::pair<double, double>> OctaveBands(double lo_hz, double hi_hz);

}  // namespace diffloc
