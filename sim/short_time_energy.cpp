#include "sim/short_time_energy.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace diffloc {
namespace {

// Windowed sums of `power` (one microphone's x², added over microphones): E(k) as documented.
std::vector<double> Windowed(const std::vector<double>& power, std::size_t microphones,
                             long long window, long long step) {
  const long long n = static_cast<long long>(power.size());
  std::vector<double> prefix(n + 1, 0.0);
  for (long long i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + power[i];
  std::vector<double> energy;
  for (long long end = window; end <= n; end += step)
    energy.push_back((prefix[end] - prefix[end - window]) / static_cast<double>(microphones));
  return energy;
}

// The band's geometric centre and its Q there (centre over bandwidth).
std::pair<double, double> CentreAndQ(double lo, double hi) {
  const double centre = std::sqrt(lo * hi);
  return {centre, centre / (hi - lo)};
}

// A second-order band-pass section (the audio-EQ cookbook's, 0 dB at its centre):
// H(z) = α (1 − z⁻²) / ((1 + α) − 2 cos ω₀ z⁻¹ + (1 − α) z⁻²), α = sin ω₀ / (2Q).
struct BandPassSection {
  double b0, a1, a2;  // normalised by a0; b1 = 0, b2 = −b0
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  BandPassSection(double fs, double lo, double hi) {
    const auto [centre, q] = CentreAndQ(lo, hi);
    const double w0 = 2 * std::numbers::pi * centre / fs;
    const double alpha = std::sin(w0) / (2 * q), a0 = 1 + alpha;
    b0 = alpha / a0;
    a1 = -2 * std::cos(w0) / a0;
    a2 = (1 - alpha) / a0;
  }
  double operator()(double x) {
    const double y = b0 * (x - x2) - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    return y;
  }
};

}  // namespace

std::vector<double> ShortTimeEnergy(const Channels& channels, long long window, long long step) {
  if (channels.empty()) return {};
  std::vector<double> power(channels.front().size(), 0.0);
  for (const std::vector<double>& x : channels)
    for (std::size_t i = 0; i < x.size(); ++i) power[i] += x[i] * x[i];
  return Windowed(power, channels.size(), window, step);
}

std::vector<double> BandShortTimeEnergy(const Channels& channels, std::size_t stride,
                                        double sample_rate_hz, double lo_hz, double hi_hz,
                                        long long window, long long step) {
  std::vector<const std::vector<double>*> heard;
  for (std::size_t m = 0; m < channels.size(); m += std::max<std::size_t>(stride, 1))
    heard.push_back(&channels[m]);
  if (heard.empty()) return {};
  const std::size_t n = heard.front()->size();
  std::vector<double> power(n, 0.0);
  const BandPassSection rest(sample_rate_hz, lo_hz, hi_hz);
  // Two microphones at a time: each filter waits on its own last output, and the other's steps
  // fill that wait.
  std::size_t m = 0;
  for (; m + 2 <= heard.size(); m += 2) {
    BandPassSection a1 = rest, a2 = rest, b1 = rest, b2 = rest;
    const std::vector<double>& xa = *heard[m];
    const std::vector<double>& xb = *heard[m + 1];
    for (std::size_t i = 0; i < n; ++i) {
      const double ya = a2(a1(xa[i])), yb = b2(b1(xb[i]));
      power[i] += ya * ya + yb * yb;
    }
  }
  for (; m < heard.size(); ++m) {
    BandPassSection first = rest, second = rest;
    for (std::size_t i = 0; i < n; ++i) {
      const double y = second(first((*heard[m])[i]));
      power[i] += y * y;
    }
  }
  return Windowed(power, heard.size(), window, step);
}

double BandPassGroupDelayS(double lo_hz, double hi_hz) {
  const auto [centre, q] = CentreAndQ(lo_hz, hi_hz);
  return 2 * (2 * q / (2 * std::numbers::pi * centre));
}

std::vector<std::pair<double, double>> OctaveBands(double lo_hz, double hi_hz) {
  std::vector<std::pair<double, double>> bands;
  if (!(lo_hz > 0)) return bands;  // no octave starts at 0 Hz
  for (double lo = lo_hz; lo < hi_hz; lo *= 2) bands.push_back({lo, std::min(2 * lo, hi_hz)});
  if (bands.size() > 1 && bands.back().second < std::sqrt(2.0) * bands.back().first) {
    const double hi = bands.back().second;
    bands.pop_back();
    bands.back().second = hi;
  }
  return bands;
}

}  // namespace diffloc
