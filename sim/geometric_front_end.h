// diffloc: the geometric front end — what an SRP-PHAT localizer (ManyEars/ODAS) would report,
// drawn from the propagation paths (DESIGN §6.4). Fast, for sweeps; the signal-level front end
// is the realistic one.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "core/odas_reader.h"
#include "core/bands.h"
#include "sim/front_end_common.h"
#include "core/propagation_paths.h"
#include "sim/source_signal.h"

namespace diffloc {

// Every default comes from the physics of the array and the room, not from the localizer's
// results:
// (the hop, the direction count and the noise level are FrontEndCommon's)
struct GeometricFrontEndOptions {
  // A path is audible when its level exceeds the noise by this much (an SRP-PHAT peak stands
  // out of the noise at a few dB of SNR).
  double snr_threshold_db = 3.0;
  // The direction error grows with wavelength over aperture: σ = spread_fraction · λ/D, with D
  // the aperture (the 0.3 m cube of the paper) and λ the path's effective wavelength. PHAT
  // weighting whitens the spectrum, so every band in which the path stands above the noise counts
  // equally, whatever its energy, and the bands combine like independent estimates
  // (σ⁻² = Σ_b σ_b⁻²): λ = (Σ_b λ_b⁻²)^−½ over those bands.
  // The background noise is spread evenly over the 8 bands; bands above max_frequency_hz (the
  // 8 kHz octave lies mostly above the 8 kHz Nyquist limit of 16 kHz sampling) do not count.
  // λ/D is the main lobe's width; a peak is located to a fraction of it. 0.15 gives about 2° for
  // a path heard in every band up to 4 kHz and 4° up to 2 kHz; at most max_spread_deg.
  double array_aperture_m = 0.3;
  double spread_fraction = 0.15;
  double max_spread_deg = 30.0;
  double max_frequency_hz = 6000.0;
  // Frame-to-frame fluctuation of a path's SRP peak (dB, Gaussian): interference with the
  // diffuse tail and sensor noise. Each hop ranks the audible paths by level + fluctuation.
  double level_fluctuation_db = 3.0;
  // Peak picking suppresses the neighbourhood of each reported peak, as SRP-PHAT/ODAS do: a path
  // within half the main lobe (0.5 λ/D, at most max_suppression_deg) of a stronger reported one
  // is not reported separately.
  double max_suppression_deg = 45.0;
  // Spurious peaks from diffuse noise: probability per hop, energy uniform in [0, max]. Noise
  // peaks in ODAS's SSL output sit around E = 0.1–0.27 (an inactive frame in introlab/odas#285),
  // below the 0.3 that readers use to drop them.
  double spurious_rate = 0.1;
  double spurious_max_energy = 0.3;
  // The delay oracle (DESIGN §5.5): each hop is one burst and every reported path carries its
  // exact arrival time plus Gaussian noise (σ delay_noise_ms), as delay_ms after the earliest of
  // the hop's audible paths (each measured with the same noise). Off: directions only, as ODAS.
  bool delays = false;
  double delay_noise_ms = 0.1;

  bool IsValid(std::string* error) const;
};

// One reported direction: unit vector in the array's frame, the normalised peak energy and, for
// a burst's arrivals, the delay after its first one — what the readers read back.
using ObservedDirection = ArrayDirection;

// One source's share of a hop: its current source → array paths in world coordinates (ignored
// when !active) and whether it sounds.
struct SourcePaths {
  const std::vector<PropagationPath>* paths = nullptr;
  bool active = false;
};

// Per hop while a source is active: the audible paths ranked by level plus a Gaussian
// fluctuation (the stronger paths win more often), peaks picked strongest first with
// neighbourhood suppression, up to max_directions; each direction rotated by a Gaussian angular
// error of spread σ; E = the path's SNR (dB) over the strongest audible path's SNR, in [0, 1].
// Spurious directions at spurious_rate, active or not (never with a delay).
class GeometricFrontEnd {
 public:
  // `speed_of_sound` (m/s, from the scenario's temperature) turns band centres into wavelengths.
  // `common` gives the noise level and the direction count.
  GeometricFrontEnd(const GeometricFrontEndOptions& options, const SignalClass& signal,
                    double speed_of_sound = kDefaultSpeedOfSound,
                    const FrontEndCommon& common = {});
  // Several sources sounding at once, source k with signal `signals[k]` (not empty).
  GeometricFrontEnd(const GeometricFrontEndOptions& options, const std::vector<SignalClass>& signals,
                    double speed_of_sound = kDefaultSpeedOfSound,
                    const FrontEndCommon& common = {});

  // Directions for one hop of the one source. `paths` are the current source→array paths
  // (ignored when !active); `world_to_array` rotates world vectors into the array's frame.
  std::vector<ObservedDirection> Hop(const std::vector<PropagationPath>& paths, bool active,
                                     const Eigen::Quaterniond& world_to_array,
                                     std::mt19937_64& rng) const;
  // One hop of several sources (`sources[k]` with signal k): the audible paths of every active
  // source are ranked, picked and suppressed together, as one SRP-PHAT map holds them all; E is
  // over the strongest of them all; the delay oracle times each source's paths after its own
  // first. For one source the same draws as the overload above.
  std::vector<ObservedDirection> Hop(const std::vector<SourcePaths>& sources,
                                     const Eigen::Quaterniond& world_to_array,
                                     std::mt19937_64& rng) const;

  // The level (dB SPL) a path of source k delivers at the array, band-weighted by its signal.
  double PathLevelDb(const PropagationPath& path, std::size_t k = 0) const;
  // The path's effective wavelength λ = (Σ_b λ_b⁻²)^−½ (m) under PHAT weighting, over the bands in
  // which it stands above the noise (0 when it is inaudible in every band).
  double PathWavelengthM(const PropagationPath& path, std::size_t k = 0) const;
  // The angular spread σ (radians) of a path's reported direction.
  double PathSpreadRad(const PropagationPath& path, std::size_t k = 0) const;

 private:
  GeometricFrontEndOptions options_;
  FrontEndCommon common_;
  double speed_of_sound_;
  std::vector<SignalClass> signals_;
  std::vector<BandArray> weights_;
};

}  // namespace diffloc
