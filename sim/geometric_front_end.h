// diffloc: the geometric front end — what an SRP-PHAT localizer (ManyEars/ODAS) would report,
// drawn from the propagation paths (DESIGN §6.4). Fast, for sweeps; the signal-level front end
// is the realistic one.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "sim/propagation_paths.h"
#include "sim/source_signal.h"

namespace diffloc {

// Every default comes from the physics of the array and the room, not from the localizer's
// results:
struct GeometricFrontEndOptions {
  double hop_s = 0.008;      // ODAS: 128 samples at 16 kHz
  int max_directions = 4;    // ODAS tracks up to 4 potential sources per hop
  // Background noise of a quiet lab or office with ventilation (about NC-30).
  double noise_level_db = 35.0;
  // A path is audible when its level exceeds the noise by this much (an SRP-PHAT peak stands
  // out of the noise at a few dB of SNR).
  double snr_threshold_db = 3.0;
  // The direction error grows with wavelength over aperture: σ = spread_fraction · λ/D, with λ
  // the path's band-energy-weighted wavelength and D the aperture (the 0.3 m cube of the paper).
  // λ/D is the main lobe's width; a peak is located to a fraction of it. 0.15 gives 5° at 2 kHz
  // (the σ_θ the localizer assumes), 20° at 500 Hz; at most max_spread_deg.
  double array_aperture_m = 0.3;
  double spread_fraction = 0.15;
  double max_spread_deg = 30.0;
  // Spurious peaks from diffuse noise: probability per hop, energy uniform in [0, max].
  double spurious_rate = 0.1;
  double spurious_max_energy = 0.5;

  bool IsValid(std::string* error) const;
};

// One reported direction: unit vector in the array's frame and the normalised peak energy.
struct ObservedDirection {
  Vec3 direction = Vec3::UnitX();
  double energy = 0;
};

// Per hop while the source is active: up to max_directions distinct audible paths, drawn
// without replacement with probability proportional to their energy; each direction rotated
// by a Gaussian angular error of spread σ; E = the path's SNR (dB) over the strongest audible
// path's SNR, in [0, 1]. Spurious directions at spurious_rate, active or not.
class GeometricFrontEnd {
 public:
  GeometricFrontEnd(const GeometricFrontEndOptions& options, const SignalClass& signal);

  // Directions for one hop. `paths` are the current source→array paths (ignored when
  // !active); `world_to_array` rotates world vectors into the array's frame.
  std::vector<ObservedDirection> Hop(const std::vector<PropagationPath>& paths, bool active,
                                     const Eigen::Quaterniond& world_to_array,
                                     std::mt19937_64& rng) const;

  // The level (dB SPL) a path delivers at the array, band-weighted by the signal.
  double PathLevelDb(const PropagationPath& path) const;
  // The angular spread σ (radians) of a path's reported direction.
  double PathSpreadRad(const PropagationPath& path) const;

 private:
  GeometricFrontEndOptions options_;
  SignalClass signal_;
  BandArray weights_;
};

}  // namespace diffloc
