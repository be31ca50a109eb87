// diffloc: which propagation path each reported direction points at — the measure of issue 5:
// out of line of sight, how often the front end reports the sound that came around an obstacle
// edge (a diffraction path) rather than off a wall or the ceiling.
#pragma once

#include <cmath>
#include <vector>

#include "scenarios/simulation.h"
#include "core/propagation_paths.h"

namespace diffloc {

struct ArrivalClasses {
  int claps = 0;  // active runs (bursts) in the truth
  // The first direction of each burst — the strongest of the first hop whose strongest peak
  // stands out of the noise (E at or above the threshold and twice the silent p99): via an
  // edge, off a surface, or neither.
  int first_edge = 0, first_surface = 0, first_unexplained = 0;
  // Bursts during which any reported direction pointed at a path via an edge.
  int any_edge = 0;
  // Every reported direction during the bursts.
  int directions = 0, edge = 0, surface = 0, unexplained = 0;
  // E: the median over bursts of each burst's highest, and the 99th percentile of each silent
  // hop's highest.
  double burst_energy_median = 0, silent_energy_p99 = 0;
};

// Classifies the directions of `simulation` (array frame; the array's orientation is taken from
// the pose at each hop) against `paths` (source→array, world frame, for a static scene): a
// direction belongs to the nearest path within `tolerance_deg`; a path with any diffraction is
// "via an edge", one with only reflections (or the direct path) is "off a surface". A burst lasts
// from its first active hop to `tail_s` after its last. Directions below `energy_threshold` are
// not counted as reported.
// The onset front end's measure (DESIGN §6.5): per onset, where its first arrival points and how
// many distinct true paths its arrivals match.
struct OnsetClasses {
  int onsets = 0;         // onsets detected
  int with_arrivals = 0;  // ... that yielded at least one arrival
  int first_edge = 0, first_surface = 0, first_unexplained = 0;
  double distinct_paths_mean = 0;  // distinct paths matched per onset with arrivals
  double arrivals_mean = 0;        // arrivals per onset with arrivals
  // |delay_ms − the matched paths' true delay difference| over the arrivals after a first one
  // that matched a path, median (NaN when none).
  double delay_error_median_ms = NAN;
};

// The path whose arrival direction is nearest to `world_dir` with cosine at least
// `cos_tolerance`, or null.
const PropagationPath* NearestPath(const Vec3& world_dir, const std::vector<PropagationPath>& paths,
                                   double cos_tolerance);

OnsetClasses ClassifyOnsets(const SimulationResult& simulation,
                            const std::vector<PropagationPath>& paths, double tolerance_deg = 10.0);

ArrivalClasses ClassifyArrivals(const SimulationResult& simulation,
                                const std::vector<PropagationPath>& paths, double energy_threshold,
                                double tolerance_deg = 10.0, double tail_s = 0.05);

}  // namespace diffloc
