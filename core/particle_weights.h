// diffloc: the particle filter's weights (DESIGN §5.2 step 2, §5.5) over a window's trees, for
// every particle at once: the trees' segments prepared once, each tree's exponent
// min_s dist²/(2σ(ℓ)²) per particle, the sum or product likelihood, the delay term. Used by
// ParticleFilter (core/particle_filter.h); split out so that the kernels' compile options
// (-fno-trapping-math, AVX2 clones) stay on this file.
#pragma once

#include <vector>

#include "core/backward_tracer.h"
#include "core/particle_filter.h"

namespace diffloc {

// A segment prepared for the weight: origin, direction, 1/|d|², |d|, the path length at its origin.
struct PreparedSegment {
  Vec3 origin, d;
  double inv_len2, len, start_length;
  double tan_sigma;  // tan σ_θ of its tree: the front end's spread, or the options' σ_θ
};

// Every tree's segments, with the tree's tan σ_θ (TreeTanSigma).
std::vector<std::vector<PreparedSegment>> Prepare(const std::vector<RayPathTree>& trees,
                                                  const ParticleFilterOptions& o);

// best(n, i) = min over tree n's segments of dist(x_i, s)²/(2σ(ℓ)²), so that g_n(x_i) =
// exp(−best); `best_out` is trees × particles, row-major.
void TreeExponents(const std::vector<Vec3>& particles,
                   const std::vector<std::vector<PreparedSegment>>& trees, double sigma_w,
                   std::vector<double>* best_out);

// log w_i for every particle from TreeExponents' `best`: log Σ_n g_n (sum) or Σ_n log(ε + g_n)
// (product); −∞ where a particle scores nothing at all.
std::vector<double> LogWeights(const std::vector<double>& best, std::size_t particles,
                               std::size_t trees, const ParticleFilterOptions& options);

// The delay term of DESIGN §5.5 for every particle (0 when delays are off or no burst has two
// delays).
std::vector<double> DelayLogs(const std::vector<Vec3>& particles,
                              const std::vector<std::vector<PreparedSegment>>& trees,
                              const std::vector<BurstDelays>& bursts,
                              const ParticleFilterOptions& o);

}  // namespace diffloc
