#include "sim/geometric_front_end.h"
#include "core/error.h"
#include "core/option_check.h"
#include "core/random_vec3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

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
    : GeometricFrontEnd(options, std::vector<SignalClass>{signal}, speed_of_sound, common) {}

GeometricFrontEnd::GeometricFrontEnd(const GeometricFrontEndOptions& options,
                                     const std::vector<SignalClass>& signals, double speed_of_sound,
                                     const FrontEndCommon& common)
    : options_(options), common_(common), speed_of_sound_(speed_of_sound), signals_(signals) {
  if (signals_.empty()) throw InputError("the geometric front end needs at least one source");
  for (const SignalClass& s : signals_) weights_.push_back(s.Weights());
}

double GeometricFrontEnd::PathLevelDb(const PropagationPath& path, std::size_t k) const {
  double energy = 0;  // relative to the free field at 1 m
  for (int b = 0; b < kNumBands; ++b) energy += weights_.at(k)[b] * std::norm(path.gain[b]);
  return signals_[k].level_db + 10.0 * std::log10(std::max(energy, 1e-300));
}

double GeometricFrontEnd::PathWavelengthM(const PropagationPath& path, std::size_t k) const {
  const double noise_per_band_db = common_.noise_level_db - 10.0 * std::log10(kNumBands);
  const BandArray& weights = weights_.at(k);
  double inverse_square = 0;
  for (int b = 0; b < kNumBands; ++b) {
    if (kBandCentresHz[b] > options_.max_frequency_hz || weights[b] <= 0) continue;
    const double level = signals_[k].level_db + 10.0 * std::log10(weights[b]) +
                         10.0 * std::log10(std::max(std::norm(path.gain[b]), 1e-300));
    if (level <= noise_per_band_db) continue;
    const double lambda = speed_of_sound_ / kBandCentresHz[b];
    inverse_square += 1.0 / (lambda * lambda);
  }
  return inverse_square > 0 ? 1.0 / std::sqrt(inverse_square) : 0.0;
}

double GeometricFrontEnd::PathSpreadRad(const PropagationPath& path, std::size_t k) const {
  return std::min(options_.spread_fraction * PathWavelengthM(path, k) / options_.array_aperture_m,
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
    v = DrawVec3(g, rng);
  } while (v.norm() < 1e-9);
  return v.normalized();
}

}  // namespace

std::vector<ObservedDirection> GeometricFrontEnd::Hop(const std::vector<PropagationPath>& paths,
                                                      bool active,
                                                      const Eigen::Quaterniond& world_to_array,
                                                      std::mt19937_64& rng) const {
  return Hop(std::vector<SourcePaths>{{&paths, active}}, world_to_array, rng);
}

std::vector<ObservedDirection> GeometricFrontEnd::Hop(const std::vector<SourcePaths>& sources,
                                                      const Eigen::Quaterniond& world_to_array,
                                                      std::mt19937_64& rng) const {
  if (sources.size() > signals_.size())
    throw std::invalid_argument("GeometricFrontEnd::Hop: more sources than signals");
  struct Audible {
    std::size_t source;
    const PropagationPath* path;
    double snr;
  };
  std::vector<Audible> audible;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    if (!sources[k].active || !sources[k].paths) continue;
    for (const PropagationPath& path : *sources[k].paths) {
      const double s = PathLevelDb(path, k) - common_.noise_level_db;
      if (s > options_.snr_threshold_db) audible.push_back({k, &path, s});
    }
  }
  std::vector<ObservedDirection> out;
  if (!audible.empty()) {
    double snr_max = audible.front().snr;
    for (const Audible& a : audible) snr_max = std::max(snr_max, a.snr);
    // Measured arrival times (ms) of the audible paths, for the delay oracle, and each source's
    // first.
    std::vector<double> arrival_ms;
    std::vector<double> first_ms(sources.size(), std::numeric_limits<double>::infinity());
    if (options_.delays) {
      std::normal_distribution<double> timing(0.0, options_.delay_noise_ms);
      for (const Audible& a : audible) {
        arrival_ms.push_back(a.path->delay_s * 1e3 + timing(rng));
        first_ms[a.source] = std::min(first_ms[a.source], arrival_ms.back());
      }
    }
    // Rank by level + fluctuation; pick strongest first, suppressing neighbourhoods.
    std::normal_distribution<double> fluctuation(0.0, options_.level_fluctuation_db);
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t i = 0; i < audible.size(); ++i)
      ranked.push_back({audible[i].snr + fluctuation(rng), static_cast<int>(i)});
    std::sort(ranked.begin(), ranked.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Vec3> picked;
    for (const auto& [score, i] : ranked) {
      if (static_cast<int>(out.size()) >= common_.max_directions) break;
      const Audible& a = audible[i];
      const PropagationPath& path = *a.path;
      const double suppression =
          std::min(0.5 * PathWavelengthM(path, a.source) / options_.array_aperture_m,
                   options_.max_suppression_deg * std::numbers::pi / 180.0);
      bool masked = false;
      for (const Vec3& p : picked)
        masked |= std::acos(std::clamp(p.dot(path.arrival_dir), -1.0, 1.0)) < suppression;
      if (masked) continue;
      picked.push_back(path.arrival_dir);
      const double spread = PathSpreadRad(path, a.source);
      const Vec3 world = Perturb(path.arrival_dir, spread, rng);
      out.push_back({world_to_array * world, std::clamp(a.snr / snr_max, 0.0, 1.0), std::nullopt});
      out.back().spread_deg = spread * 180.0 / std::numbers::pi;
      if (options_.delays) out.back().delay_ms = arrival_ms[i] - first_ms[a.source];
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
