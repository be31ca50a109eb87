#include "sim/geometric_front_end.h"
#include "core/error.h"
#include "core/option_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace diffloc {

bool GeometricFrontEndOptions::IsValid(std::string* error) const {
  // Named as in a scenario's frontend map.
  const OptionCheck c(error);
  return c.Finite("snr_threshold_db", snr_threshold_db) &&
         c.Positive("array_aperture_m", array_aperture_m) &&
         c.NonNegative("spread_fraction", spread_fraction) &&
         c.InRange("max_spread_deg", max_spread_deg, 0, 90) &&
         c.Positive("max_frequency_hz", max_frequency_hz) &&
         c.NonNegative("level_fluctuation_db", level_fluctuation_db) &&
         c.InRange("max_suppression_deg", max_suppression_deg, 0, 180) &&
         c.InRange("spurious_rate", spurious_rate, 0, 1) &&
         c.InRange("spurious_max_energy", spurious_max_energy, 0, 1) &&
         c.InRange("delay_noise_ms", delay_noise_ms, 0, 100);
}

GeometricFrontEnd::GeometricFrontEnd(const GeometricFrontEndOptions& options,
                                     const SignalClass& signal, double speed_of_sound,
                                     const FrontEndCommon& common)
    : options_(options),
      common_(common),
      speed_of_sound_(speed_of_sound),
      signal_(signal),
      weights_(signal.Weights()) {}

double GeometricFrontEnd::PathLevelDb(const PropagationPath& path) const {
  double energy = 0;  // relative to the free field at 1 m
  for (int b = 0; b < kNumBands; ++b) energy += weights_[b] * std::norm(path.gain[b]);
  return signal_.level_db + 10.0 * std::log10(std::max(energy, 1e-300));
}

double GeometricFrontEnd::PathWavelengthM(const PropagationPath& path) const {
  const double noise_per_band_db = common_.noise_level_db - 10.0 * std::log10(kNumBands);
  double inverse_square = 0;
  for (int b = 0; b < kNumBands; ++b) {
    if (kBandCentresHz[b] > options_.max_frequency_hz || weights_[b] <= 0) continue;
    const double level = signal_.level_db + 10.0 * std::log10(weights_[b]) +
                         10.0 * std::log10(std::max(std::norm(path.gain[b]), 1e-300));
    if (level <= noise_per_band_db) continue;
    const double lambda = speed_of_sound_ / kBandCentresHz[b];
    inverse_square += 1.0 / (lambda * lambda);
  }
  return inverse_square > 0 ? 1.0 / std::sqrt(inverse_square) : 0.0;
}

double GeometricFrontEnd::PathSpreadRad(const PropagationPath& path) const {
  return std::min(options_.spread_fraction * PathWavelengthM(path) / options_.array_aperture_m,
                  options_.max_spread_deg * std::numbers::pi / 180.0);
}

namespace {

// d rotated by a 2D Gaussian angle of standard deviation sigma (per axis) about itself.
Vec3 Perturb(const Vec3& d, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, sigma);
  const Vec3 u = d.unitOrthogonal();
  const Vec3 v = d.cross(u);
  const double a = g(rng), b = g(rng);
  const double angle = std::hypot(a, b);
  if (angle <= 0) return d;
  const Vec3 axis_in_plane = (a * u + b * v) / angle;  // the way the direction tips
  return (std::cos(angle) * d + std::sin(angle) * axis_in_plane).normalized();
}

Vec3 RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v;
  do {
    v = Vec3(g(rng), g(rng), g(rng));
  } while (v.norm() < 1e-9);
  return v.normalized();
}

}  // namespace

std::vector<ObservedDirection> GeometricFrontEnd::Hop(const std::vector<PropagationPath>& paths,
                                                      bool active,
                                                      const Eigen::Quaterniond& world_to_array,
                                                      std::mt19937_64& rng) const {
  std::vector<ObservedDirection> out;
  if (active) {
    std::vector<double> snr;
    std::vector<int> audible;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const double s = PathLevelDb(paths[i]) - common_.noise_level_db;
      if (s > options_.snr_threshold_db) {
        audible.push_back(static_cast<int>(i));
        snr.push_back(s);
      }
    }
    if (!audible.empty()) {
      const double snr_max = *std::max_element(snr.begin(), snr.end());
      // Measured arrival times (ms) of the audible paths, for the delay oracle.
      std::vector<double> arrival_ms;
      double first_ms = std::numeric_limits<double>::infinity();
      if (options_.delays) {
        std::normal_distribution<double> timing(0.0, options_.delay_noise_ms);
        for (int i : audible) {
          arrival_ms.push_back(paths[i].delay_s * 1e3 + timing(rng));
          first_ms = std::min(first_ms, arrival_ms.back());
        }
      }
      // Rank by level + fluctuation; pick strongest first, suppressing neighbourhoods.
      std::normal_distribution<double> fluctuation(0.0, options_.level_fluctuation_db);
      std::vector<std::pair<double, int>> ranked;
      for (std::size_t i = 0; i < audible.size(); ++i)
        ranked.push_back({snr[i] + fluctuation(rng), static_cast<int>(i)});
      std::sort(ranked.begin(), ranked.end(),
                [](const auto& a, const auto& b) { return a.first > b.first; });
      std::vector<Vec3> picked;
      for (const auto& [score, i] : ranked) {
        if (static_cast<int>(out.size()) >= common_.max_directions) break;
        const PropagationPath& path = paths[audible[i]];
        const double suppression =
            std::min(0.5 * PathWavelengthM(path) / options_.array_aperture_m,
                     options_.max_suppression_deg * std::numbers::pi / 180.0);
        bool masked = false;
        for (const Vec3& p : picked)
          masked |= std::acos(std::clamp(p.dot(path.arrival_dir), -1.0, 1.0)) < suppression;
        if (masked) continue;
        picked.push_back(path.arrival_dir);
        const double spread = PathSpreadRad(path);
        const Vec3 world = Perturb(path.arrival_dir, spread, rng);
        out.push_back(
            {world_to_array * world, std::clamp(snr[i] / snr_max, 0.0, 1.0), std::nullopt});
        out.back().spread_deg = spread * 180.0 / std::numbers::pi;
        if (options_.delays) out.back().delay_ms = arrival_ms[i] - first_ms;
      }
    }
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  if (uniform(rng) < options_.spurious_rate) {
    ObservedDirection spurious{RandomUnit(rng), uniform(rng) * options_.spurious_max_energy,
                               std::nullopt};
    if (static_cast<int>(out.size()) < common_.max_directions) {
      out.push_back(spurious);
    } else {
      out.back() = spurious;
    }
  }
  return out;
}

}  // namespace diffloc
