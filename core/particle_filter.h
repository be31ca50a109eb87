// diffloc: Monte-Carlo localization of the source where the ray-path trees meet
// (paper Sec. 3.4 after RA-SSL; DESIGN §5.2).
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/backward_tracer.h"
#include "core/bands.h"
#include "core/forward_scoring.h"
#include "core/ray_caster.h"

namespace diffloc {

// How the per-tree scores g_n(x) combine into a particle's weight (DESIGN §5.2).
enum class Likelihood {
  kProduct,  // log w = Σ_n log(ε + g_n): every arrival must be explained (diffloc's default)
  kSum,      // w = Σ_n g_n: the paper's and RA-SSL's weight
  kForward,  // the forward likelihood alone (DESIGN §5.6); the trees only propose particles
  kHybrid,   // product (with its delay term) × forward
};

// Whether the likelihood asks the forward model (DESIGN §5.6).
inline bool UsesForward(Likelihood l) {
  return l == Likelihood::kForward || l == Likelihood::kHybrid;
}

// Where new particles come from: the first window's and the recovery draws (DESIGN §5.2).
enum class ParticleDraw {
  kUniform,  // uniform in the free space of the box (the paper, RA-SSL)
  kRays,     // near the window's ray-path trees: a point along a segment (chosen by length,
          // trees alike), spread by σ(ℓ) — the sensor-based draw of Mixture MCL (Thrun, Fox,
          // Burgard & Dellaert 2001)
};

// Whether the delays between a burst's arrivals weigh the particles (DESIGN §5.5).
enum class DelayUse {
  kAuto,  // when the observations carry them
  kOff,   // directions only (the paper)
};

// The arrivals of one burst that carry a delay: which tree each one's direction joined and its
// time after the burst's first arrival. Only delays of the same burst are compared.
struct BurstDelays {
  struct Arrival {
    int tree = -1;     // index into the window's trees
    double tau_s = 0;  // τ_n, s
  };
  std::vector<Arrival> arrivals;
};

// Where each tree's σ_θ comes from (DESIGN §6.6): σ_θ for every tree (the paper's way); the
// front end's spread of its direction when the observation carries one (`spread_deg`), else σ_θ;
// or the larger of the two (a wide speech peak widens the ray, a sharp one keeps σ_θ, which also
// stands for the mesh's and the model's errors).
enum class DirectionSpread { kSigmaTheta, kObserved, kWidened };

// When the cloud counts as an estimate (DESIGN §5.2, step 3).
enum class Convergence {
  kAxis,  // √λ_max(Σ) < σ_axis: small in every direction (diffloc's default)
  kDet,   // det Σ < σ_c: the paper's generalized variance; a line-shaped cloud passes
};

struct ParticleFilterOptions {
  int N_p = 100;          // N_p: particles (the paper's value)
  double sigma_m = 0.15;  // σ_m: motion noise per window, m
  double sigma_w = 0.3;   // σ_w: ray width at the array, m
  double sigma_theta_deg =
      5.0;  // σ_θ: angular spread of the front end; the width grows as ℓ·tan σ_θ
  DirectionSpread direction_spread = DirectionSpread::kSigmaTheta;
  Likelihood likelihood = Likelihood::kProduct;
  double epsilon = 0.2;  // ε: the floor of each tree's factor under `product`
  // β: under `forward` and `hybrid` the forward log-likelihood enters the log weight times β
  // (a tempered likelihood: β < 1 trusts the forward model less than the trees, for rooms where
  // it is wrong). 1 is DESIGN §5.6 as written.
  double forward_weight = 1.0;
  Convergence convergence = Convergence::kAxis;
  // σ_axis, m: `axis` converges when √λ_max(Σ) is below it. The cut-off error's c (2 m): a
  // cloud is reported unless its largest standard deviation is as large as the error at which
  // an answer counts as none, and each estimate carries axis_m for a stricter threshold of the
  // user's own. (DESIGN's first value was 0.5 m; docs/decisions/2026-12-17-cutoff-error.md and
  // 2026-12-20-report-elongated-clouds.md say why it moved: the cut-off error falls as σ_axis
  // grows, and has almost all of its fall by c.)
  double sigma_axis = 2.0;
  double sigma_c = 0.5;  // σ_c: `det` converges when the generalized variance det Σ is below it
  // No particle within r_0 of the array: the source is not the robot. Every ray starts at the
  // array, so a point within about 3σ_w of it lies near every tree, and under `product` the shell
  // at r_0 explains every arrival a little, which can beat the source that explains some of them
  // well; 1 m (past 3σ_w) removes that pull (the diffloc preset's; the paper preset keeps
  // DESIGN's first 0.5 m; docs/decisions/2026-12-20-keep-away-from-the-array.md).
  double r_0 = 1.0;
  double recovery_fraction = 0.05;          // share replaced by new draws after resampling
  ParticleDraw draw = ParticleDraw::kRays;  // where the first and the recovery draws come from
  double box_margin = 0.1;    // particles stay in the mesh's bounds shrunk by this much
  int motion_tries = 4;       // a move into a solid, out of the box or into the r_0 ball is redrawn
                              // this many times before the particle stays where it was
  int uniform_tries = 10000;  // uniform draws before "no free space" is an error
  // Delays between arrivals (DESIGN §5.5): residual r_n = τ_n − ℓ_n(x)/c against the burst's
  // fitted emission time, scored as g_n · log(ε_τ + exp(−(r_n − t̂₀)²/(2σ_τ²))).
  DelayUse delays = DelayUse::kAuto;
  double sigma_tau_ms = 0.5;  // σ_τ: 0.5 ms ≈ 17 cm of path
  double epsilon_tau = 0.2;   // ε_τ: the floor of each arrival's delay factor
  // c, m/s, turns path lengths into delays: dry air near 20 °C unless a parameter file says
  // otherwise (the harness gives the scenario's, from its temperature).
  double speed_of_sound = kDefaultSpeedOfSound;

  bool IsValid(std::string* error) const;
};

struct FilterEstimate {
  bool converged = false;  // by the options' convergence test
  Vec3 mean = Vec3::Zero();
  double gv = 0;      // generalized variance det Σ of the weighted particles
  double axis_m = 0;  // √λ_max(Σ): the cloud's largest standard deviation, m
  double ess = 0;     // effective sample size (Σw)² / Σw² before resampling
};

// tan σ_θ(n) of tree n under `o.direction_spread`, from its spread_deg (when reported) and
// o.sigma_theta_deg.
double TreeTanSigma(const RayPathTree& tree, const ParticleFilterOptions& o);

class ParticleFilter {
 public:
  // `bounds`: the mesh's bounds (shrunk by the margin); `caster` tells free space from solids
  // and is shared: the filter keeps it alive, whoever else holds it.
  ParticleFilter(const Box3& bounds, std::shared_ptr<const RayCaster> caster,
                 const ParticleFilterOptions& options, std::uint64_t seed);

  // One window with observations: move, weigh by the trees, estimate, resample and inject.
  // Particles are drawn the first time (by options.draw: near the trees' rays, or uniform in free
  // space; away from the array either way). Throws InputError when no point of free space is
  // found in `uniform_tries` draws.
  // `bursts` (may be empty) add the delay term of DESIGN §5.5 unless options.delays is off.
  // `forward` scores the particles under the forward and hybrid likelihoods (DESIGN §5.6); it is
  // required for them and ignored otherwise.
  FilterEstimate Update(const std::vector<RayPathTree>& trees, const Vec3& array,
                        const std::vector<BurstDelays>& bursts = {},
                        const ForwardWindow* forward = nullptr);

  // g_n(x) = max_{s ∈ R_n} exp(−dist(x, s)² / (2σ(ℓ)²)) for every tree, with ℓ the path length
  // from the array to the segment's foot and σ(ℓ) = σ_w + ℓ·tan σ_θ(n) (DESIGN §5.2, §6.6).
  std::vector<double> TreeScores(const Vec3& x, const std::vector<RayPathTree>& trees) const;

  // The unnormalised weight of a point: Σ_n g_n (sum) or Π_n (ε + g_n) (product), times the
  // delay factor of `bursts` (when delays are used).
  double Weight(const Vec3& x, const std::vector<RayPathTree>& trees,
                const std::vector<BurstDelays>& bursts = {}) const;
  // log of the delay factor alone at x (0 without bursts or with delays off).
  double DelayLogFactor(const Vec3& x, const std::vector<RayPathTree>& trees,
                        const std::vector<BurstDelays>& bursts) const;

  const std::vector<Vec3>& particles() const { return particles_; }
  bool initialised() const { return !particles_.empty(); }
  const ParticleFilterOptions& options() const { return options_; }

 private:
  Vec3 DrawUniform(const Vec3& array);
  // A draw near the trees (ParticleDraw::kRays); uniform when the trees have no segment or no
  // admissible point is found near them.
  Vec3 DrawNearRays(const std::vector<RayPathTree>& trees, const Vec3& array);
  Vec3 DrawNew(const std::vector<RayPathTree>& trees, const Vec3& array);
  bool Admissible(const Vec3& x, const Vec3& array) const;  // in the box, the air, beyond r_0
  void Move(Vec3* x, const Vec3& array);
  // Step 2 of Update: each particle's log weight under the options' likelihood, the delay term
  // of `bursts` and, under the forward likelihoods, `forward`'s (not normalised).
  std::vector<double> Weigh(const std::vector<RayPathTree>& trees,
                            const std::vector<BurstDelays>& bursts,
                            const ForwardWindow* forward) const;
  // Step 4: systematic resampling by the normalised weights `w`, then recovery_fraction of the
  // particles replaced by new draws.
  void Resample(const std::vector<double>& w, const std::vector<RayPathTree>& trees,
                const Vec3& array);

  Box3 box_;
  std::shared_ptr<const RayCaster> caster_;
  ParticleFilterOptions options_;
  std::mt19937_64 rng_;
  std::vector<Vec3> particles_;
};

}  // namespace diffloc
