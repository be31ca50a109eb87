// diffloc: the 8 octave bands of the simulator and the speed of sound (DESIGN §3).
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

namespace diffloc {

inline constexpr int kNumBands = 8;
inline constexpr std::array<double, kNumBands> kBandCentresHz = {63,   125,  250,  500,
                                                                 1000, 2000, 4000, 8000};
using BandArray = std::array<double, kNumBands>;
using BandComplex = std::array<std::complex<double>, kNumBands>;

inline constexpr double kDefaultSpeedOfSound = 343.0;  // m/s, dry air near 20 °C

// Speed of sound in dry air at `temperature_c` (c = 331.3 √(1 + T/273.15) m/s).
inline double SpeedOfSound(double temperature_c) {
  return 331.3 * std::sqrt(1.0 + temperature_c / 273.15);
}

// Wavenumber k = 2πf/c of band b.
inline double Wavenumber(int band, double speed_of_sound) {
  return 2.0 * std::numbers::pi * kBandCentresHz[band] / speed_of_sound;
}

}  // namespace diffloc
