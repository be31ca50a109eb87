// diffloc: Monte-Carlo localization of the source where the ray-path trees meet
// (paper Sec. 3.4 after RA-SSL; DESIGN §5.2).
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/backward_tracer.h"
#include "core/ray_caster.h"

namespace diffloc {

struct ParticleFilterOptions {
  int N_p = 100;          // N_p: particles (the paper's value)
  double sigma_m = 0.15;  // σ_m: motion noise per window, m
  double sigma_w = 0.3;   // σ_w: ray width at the array, m
  double sigma_theta_deg =
      5.0;  // σ_θ: angular spread of the front end; the width grows as ℓ·tan σ_θ
  double sigma_c = 0.5;  // σ_c: converged when the generalized variance det Σ is below it
  double r_0 = 0.5;      // no particle within r_0 of the array: the source is not the robot
  double recovery_fraction = 0.05;  // share replaced by uniform particles after resampling
  double box_margin = 0.1;          // particles stay in the mesh's bounds shrunk by this much

  bool IsValid(std::string* error) const;
};

struct FilterEstimate {
  bool converged = false;  // GV < σ_c
  Vec3 mean = Vec3::Zero();
  double gv = 0;  // generalized variance det Σ of the weighted particles
};

class ParticleFilter {
 public:
  // `bounds`: the mesh's bounds (shrunk by the margin); `caster` tells free space from solids.
  ParticleFilter(const Box3& bounds, const RayCaster& caster, const ParticleFilterOptions& options,
                 std::uint64_t seed);

  // One window with observations: move, weigh by the trees, estimate, resample and inject.
  // Particles are drawn the first time (uniform in free space, away from the array).
  FilterEstimate Update(const std::vector<RayPathTree>& trees, const Vec3& array);

  // The unnormalised weight of a point: Σ_n max_{s ∈ R_n} exp(−dist(x, s)² / (2σ(ℓ)²)), with ℓ
  // the path length from the array to the segment's foot and σ(ℓ) = σ_w + ℓ·tan σ_θ.
  double Weight(const Vec3& x, const std::vector<RayPathTree>& trees) const;

  const std::vector<Vec3>& particles() const { return particles_; }
  bool initialised() const { return !particles_.empty(); }

 private:
  Vec3 DrawUniform(const Vec3& array);
  void KeepAwayFromArray(Vec3* x, const Vec3& array) const;

  Box3 box_;
  const RayCaster& caster_;
  ParticleFilterOptions options_;
  double tan_sigma_theta_;
  std::mt19937_64 rng_;
  std::vector<Vec3> particles_;
};

}  // namespace diffloc
