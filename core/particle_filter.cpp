#include "core/particle_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/check.h"
#include "core/error.h"
#include "core/free_space.h"
#include "core/option_check.h"

namespace diffloc {

bool ParticleFilterOptions::IsValid(std::string* error) const {
  const OptionCheck c(error);
  return c.InRange("N_p", N_p, 1, 1e6) && c.Positive("sigma_m", sigma_m) &&
         c.Positive("sigma_w", sigma_w) && c.Positive("sigma_c", sigma_c) &&
         c.Positive("sigma_axis", sigma_axis) &&
         c.InRange("sigma_theta_deg", sigma_theta_deg, 0, 90, false, true) &&
         c.InRange("epsilon", epsilon, 0, 10) && c.NonNegative("r_0", r_0) &&
         c.InRange("recovery_fraction", recovery_fraction, 0, 1) &&
         c.NonNegative("box_margin", box_margin) &&
         c.InRange("motion_tries", motion_tries, 1, 1000) &&
         c.InRange("uniform_tries", uniform_tries, 1, 1e8) &&
         c.InRange("sigma_tau_ms", sigma_tau_ms, 0, 100, true) &&
         c.InRange("epsilon_tau", epsilon_tau, 0, 10) &&
         c.InRange("speed_of_sound", speed_of_sound, 100, 2000);
}

double TreeTanSigma(const RayPathTree& tree, const ParticleFilterOptions& o) {
  double deg = o.sigma_theta_deg;
  if (tree.spread_deg && o.direction_spread == DirectionSpread::kObserved) deg = *tree.spread_deg;
  if (tree.spread_deg && o.direction_spread == DirectionSpread::kWidened)
    deg = std::max(deg, *tree.spread_deg);
  return std::tan(deg * std::numbers::pi / 180.0);
}

ParticleFilter::ParticleFilter(const Box3& bounds, std::shared_ptr<const RayCaster> caster,
                               const ParticleFilterOptions& options, std::uint64_t seed)
    : caster_(std::move(caster)), options_(options), rng_(seed) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("particle filter options: " + why);
  if (!caster_) throw std::invalid_argument("ParticleFilter: no ray caster");
  box_ = Box3(bounds.min() + Vec3::Constant(options.box_margin),
              bounds.max() - Vec3::Constant(options.box_margin));
  if (box_.isEmpty() || !(box_.sizes().minCoeff() > 0))
    throw InputError("particle filter: the mesh's bounds are too small for the particles");
}

bool ParticleFilter::Admissible(const Vec3& x, const Vec3& array) const {
  return box_.contains(x) && (x - array).norm() >= options_.r_0 && InFreeSpace(*caster_, x);
}

Vec3 ParticleFilter::DrawUniform(const Vec3& array) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 x;
  for (int attempt = 0; attempt < options_.uniform_tries; ++attempt) {
    for (int k = 0; k < 3; ++k) x[k] = box_.min()[k] + u(rng_) * box_.sizes()[k];
    if (Admissible(x, array)) return x;
  }
  std::ostringstream msg;
  msg << "particle filter: no point of free space found in " << options_.uniform_tries
      << " uniform draws inside the mesh's bounds (beyond r_0 = " << options_.r_0
      << " m of the array): is the mesh closed around the robot, with its normals into the air?";
  throw InputError(msg.str());
}

Vec3 ParticleFilter::DrawNearRays(const std::vector<RayPathTree>& trees, const Vec3& array) {
  std::vector<const RayPathTree*> usable;
  for (const RayPathTree& t : trees)
    if (!t.segments.empty()) usable.push_back(&t);
  if (usable.empty()) return DrawUniform(array);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int attempt = 0; attempt < 64; ++attempt) {
    // A tree (all alike), a segment by its length, a point along it, spread by σ(ℓ).
    const RayPathTree& tree = *usable[std::min<std::size_t>(
        usable.size() - 1, static_cast<std::size_t>(u(rng_) * usable.size()))];
    double total = 0;
    for (const RaySegment& seg : tree.segments) total += (seg.end - seg.origin).norm();
    double pick = u(rng_) * total;
    const RaySegment* chosen = &tree.segments.back();
    for (const RaySegment& seg : tree.segments) {
      const double len = (seg.end - seg.origin).norm();
      if (pick <= len) {
        chosen = &seg;
        break;
      }
      pick -= len;
    }
    const double s = u(rng_);
    const Vec3 d = chosen->end - chosen->origin;
    const double sigma =
        options_.sigma_w + (chosen->start_length + s * d.norm()) * TreeTanSigma(tree, options_);
    const Vec3 foot = chosen->origin + s * d;  // on a ray segment: in the air
    const Vec3 x = foot + sigma * Vec3(gauss(rng_), gauss(rng_), gauss(rng_));
    if (!box_.contains(x) || (x - array).norm() < options_.r_0) continue;
    // As a move from the foot: no surface crossed, still in the air (one occlusion query).
    if (!caster_->Occluded(foot, x, 0.0) || InFreeSpace(*caster_, x)) return x;
  }
  return DrawUniform(array);
}

Vec3 ParticleFilter::DrawNew(const std::vector<RayPathTree>& trees, const Vec3& array) {
  return options_.draw == ParticleDraw::kRays ? DrawNearRays(trees, array) : DrawUniform(array);
}

// Step 1 of DESIGN §5.2: x += N(0, σ_m² I), redrawn when the move leaves the box, comes within
// r_0 of the array or enters a solid; after motion_tries the particle stays (unless the array
// itself has come within r_0 of it: then it is drawn anew). A move that crosses no surface stays
// in the air it started in (one occlusion query); one that crosses a surface is tested in full (it
// may have passed a thin screen into the air beyond).
void ParticleFilter::Move(Vec3* x, const Vec3& array) {
  std::normal_distribution<double> motion(0.0, options_.sigma_m);
  for (int attempt = 0; attempt < options_.motion_tries; ++attempt) {
    const Vec3 next = *x + Vec3(motion(rng_), motion(rng_), motion(rng_));
    if (!box_.contains(next) || (next - array).norm() < options_.r_0) continue;
    if (caster_->Occluded(*x, next, 0.0) && !InFreeSpace(*caster_, next)) continue;
    *x = next;
    return;
  }
  if ((*x - array).norm() < options_.r_0) *x = DrawUniform(array);
}

namespace {

// A segment prepared for the weight: origin, direction, 1/|d|², |d|, the path length at its origin.
struct PreparedSegment {
  Vec3 origin, d;
  double inv_len2, len, start_length;
  double tan_sigma;  // tan σ_θ of its tree: the front end's spread, or the options' σ_θ
};

std::vector<std::vector<PreparedSegment>> Prepare(const std::vector<RayPathTree>& trees,
                                                  const ParticleFilterOptions& o) {
  std::vector<std::vector<PreparedSegment>> out(trees.size());
  for (std::size_t n = 0; n < trees.size(); ++n) {
    const double tan_sigma = TreeTanSigma(trees[n], o);
    for (const RaySegment& s : trees[n].segments) {
      const Vec3 d = s.end - s.origin;
      const double len2 = d.squaredNorm();
      out[n].push_back(
          {s.origin, d, len2 > 0 ? 1.0 / len2 : 0.0, std::sqrt(len2), s.start_length, tan_sigma});
    }
  }
  return out;
}

// For every particle i and tree n, best(n, i) = min_s dist²/(2σ(ℓ)²), so g_n(x_i) = exp(−best).
// Computed segment by segment over particle coordinates stored apart (x, y, z arrays), which the
// compiler turns into vector instructions; built for AVX2 and for the baseline, chosen at run time
// (GCC function multiversioning). `best` is trees × particles, row-major.
__attribute__((target_clones("avx2", "default"))) void TreeExponents(
    const std::vector<Vec3>& particles, const std::vector<std::vector<PreparedSegment>>& trees,
    double sigma_w, std::vector<double>* best_out) {
  const std::size_t n = particles.size();
  std::vector<double> px(n), py(n), pz(n);
  for (std::size_t i = 0; i < n; ++i) {
    px[i] = particles[i].x();
    py[i] = particles[i].y();
    pz[i] = particles[i].z();
  }
  best_out->assign(n * trees.size(), std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < trees.size(); ++t) {
    double* best = best_out->data() + t * n;
    for (const PreparedSegment& s : trees[t]) {
      const double ox = s.origin.x(), oy = s.origin.y(), oz = s.origin.z();
      const double dx = s.d.x(), dy = s.d.y(), dz = s.d.z();
      const double inv_len2 = s.inv_len2;
      const double sigma0 = sigma_w + s.start_length * s.tan_sigma;
      const double sigma_slope = s.len * s.tan_sigma;
      for (std::size_t i = 0; i < n; ++i) {
        const double rx = px[i] - ox, ry = py[i] - oy, rz = pz[i] - oz;
        double along = (rx * dx + ry * dy + rz * dz) * inv_len2;
        along = along < 0.0 ? 0.0 : (along > 1.0 ? 1.0 : along);
        const double ex = rx - along * dx, ey = ry - along * dy, ez = rz - along * dz;
        const double sigma = sigma0 + along * sigma_slope;
        const double value = (ex * ex + ey * ey + ez * ez) / (2.0 * sigma * sigma);
        best[i] = value < best[i] ? value : best[i];
      }
    }
  }
}

// log w_i for every particle (DESIGN §5.2 step 2): log Σ_n g_n (sum) or Σ_n log(ε + g_n)
// (product). −∞ where a particle scores nothing at all.
std::vector<double> LogWeights(const std::vector<double>& best, std::size_t particles,
                               std::size_t trees, const ParticleFilterOptions& options) {
  std::vector<double> log_w(particles, 0.0);
  if (options.likelihood == Likelihood::kSum) {
    std::vector<double> sum(particles, 0.0);
    for (std::size_t t = 0; t < trees; ++t)
      for (std::size_t i = 0; i < particles; ++i) {
        const double b = best[t * particles + i];
        if (b < 700) sum[i] += std::exp(-b);
      }
    for (std::size_t i = 0; i < particles; ++i) log_w[i] = std::log(sum[i]);  // log 0 = −∞
  } else {
    // Σ_n log(ε + g_n) as the log of the running product Π_n (ε + g_n): one log per particle
    // instead of one per tree. The product is folded into the log before it could underflow
    // (factors can be as small as ε, or 0 when ε = 0).
    // Beyond b = 54 ln 2 − ln ε, e^−b is below half an ulp of ε: the factor is ε exactly and
    // needs no exp.
    const double exact_epsilon =
        options.epsilon > 0 ? 54.0 * std::numbers::ln2 - std::log(options.epsilon) : 700.0;
    for (std::size_t i = 0; i < particles; ++i) {
      double product = 1.0, log_sum = 0.0;
      for (std::size_t t = 0; t < trees; ++t) {
        const double b = best[t * particles + i];
        product *= options.epsilon + (b < exact_epsilon ? std::exp(-b) : 0.0);
        if (product < 1e-150) {
          log_sum += std::log(product);  // −∞ for an exact 0
          product = 1.0;
        }
      }
      log_w[i] = log_sum + std::log(product);
    }
  }
  return log_w;
}

// The segments of one tree that could explain a particle, for the delay term (DESIGN §5.5): the
// kCandidates best by exponent e = dist²/(2σ(ℓ)²), each with the path length ℓ = the length
// from the array to the segment's origin plus the straight line from there to the particle: the
// path bends where the segment begins (at the array, a reflection or an edge), not at the foot.
// DESIGN's "to the foot, plus the distance to x" adds the perpendicular offset to the length —
// 1.5 ms at 0.5 m off a diffraction ray — and measured worse (oracle delays, DA-SSL, median
// [IQR] over 10 seeds, foot against origin: paper room 0.34 [0.30, 0.41] against 0.17 [0.17,
// 0.20] m, partition 0.30 [0.27, 0.35] against 0.22 [0.21, 0.29], line of sight 0.33 [0.26, 0.43]
// against 0.22 [0.21, 0.27]; the L corridor the other way: 1.31 [0.98, 3.25] against 3.58
// [1.46, 6.08]).
struct Candidate {
  double e = std::numeric_limits<double>::infinity();
  double length = 0;
};
constexpr int kCandidates = 6;
// Segments whose factor is below e^−kCandidateSpread of the best one are not candidates.
constexpr double kCandidateSpread = 8.0;
using CandidateSet = std::array<Candidate, kCandidates>;  // sorted by e, unused ones at +∞

// candidates[t * n + i]: tree t, particle i; only for the trees some burst uses.
std::vector<CandidateSet> DelayCandidates(const std::vector<Vec3>& particles,
                                          const std::vector<std::vector<PreparedSegment>>& trees,
                                          const std::vector<bool>& used, double sigma_w) {
  const std::size_t n = particles.size();
  std::vector<CandidateSet> out(trees.size() * n);
  for (std::size_t t = 0; t < trees.size(); ++t) {
    if (!used[t]) continue;
    for (std::size_t i = 0; i < n; ++i) {
      CandidateSet& set = out[t * n + i];
      for (const PreparedSegment& s : trees[t]) {
        const Vec3 r = particles[i] - s.origin;
        const double along = std::clamp(r.dot(s.d) * s.inv_len2, 0.0, 1.0);
        const Vec3 offset = r - along * s.d;
        const double dist = offset.norm();
        const double sigma = sigma_w + (s.start_length + along * s.len) * s.tan_sigma;
        const double e = dist * dist / (2.0 * sigma * sigma);
        if (!(e < set.back().e) || e > set.front().e + kCandidateSpread) continue;
        Candidate c{e, s.start_length + (particles[i] - s.origin).norm()};
        for (Candidate& slot : set)
          if (c.e < slot.e) std::swap(c, slot);  // insertion: the set stays sorted
      }
    }
  }
  return out;
}

// Σ_b Σ_n g_n · log(ε_τ + exp(−(r_n − t̂₀)²/(2σ_τ²))) for particle i, r_n = τ_n − ℓ_n/c and
// t̂₀ = Σ g_n r_n / Σ g_n. Each arrival's segment is chosen jointly for its distance and its delay:
// start from the nearest, fit t̂₀, then take the candidate minimising e + (r − t̂₀)²/(2σ_τ²),
// refit, twice. Bursts with fewer than two delays carry no information and add nothing.
double DelayLog(std::size_t i, std::size_t n, const std::vector<CandidateSet>& candidates,
                const std::vector<BurstDelays>& bursts, const ParticleFilterOptions& o) {
  const double c = o.speed_of_sound;
  const double inv_2s2 = 1.0 / (2.0 * std::pow(o.sigma_tau_ms * 1e-3, 2));
  double total = 0;
  std::vector<const Candidate*> chosen;
  for (const BurstDelays& burst : bursts) {
    if (burst.arrivals.size() < 2) continue;
    chosen.assign(burst.arrivals.size(), nullptr);
    for (std::size_t a = 0; a < burst.arrivals.size(); ++a)
      chosen[a] = &candidates[burst.arrivals[a].tree * n + i][0];
    auto fit = [&] {
      double sg = 0, sgr = 0;
      for (std::size_t a = 0; a < chosen.size(); ++a) {
        if (!std::isfinite(chosen[a]->e)) continue;
        const double g = std::exp(-chosen[a]->e);
        sg += g;
        sgr += g * (burst.arrivals[a].tau_s - chosen[a]->length / c);
      }
      return sg > 1e-300 ? std::optional<double>(sgr / sg) : std::nullopt;
    };
    std::optional<double> t0 = fit();
    if (!t0) continue;  // the particle is on none of the burst's trees
    for (int round = 0; round < 2; ++round) {
      for (std::size_t a = 0; a < chosen.size(); ++a) {
        const CandidateSet& set = candidates[burst.arrivals[a].tree * n + i];
        double best = std::numeric_limits<double>::infinity();
        for (const Candidate& cand : set) {
          if (!std::isfinite(cand.e)) break;
          const double r = burst.arrivals[a].tau_s - cand.length / c - *t0;
          const double cost = cand.e + r * r * inv_2s2;
          if (cost < best) {
            best = cost;
            chosen[a] = &cand;
          }
        }
      }
      t0 = fit();
      if (!t0) break;
    }
    if (!t0) continue;
    for (std::size_t a = 0; a < chosen.size(); ++a) {
      if (!std::isfinite(chosen[a]->e)) continue;
      const double r = burst.arrivals[a].tau_s - chosen[a]->length / c - *t0;
      total += std::exp(-chosen[a]->e) * std::log(o.epsilon_tau + std::exp(-r * r * inv_2s2));
    }
  }
  return total;
}

// The delay term for every particle (0 when delays are off or no burst has two delays).
std::vector<double> DelayLogs(const std::vector<Vec3>& particles,
                              const std::vector<std::vector<PreparedSegment>>& trees,
                              const std::vector<BurstDelays>& bursts,
                              const ParticleFilterOptions& o) {
  std::vector<double> out(particles.size(), 0.0);
  if (o.delays == DelayUse::kOff) return out;
  std::vector<bool> used(trees.size(), false);
  bool any = false;
  for (const BurstDelays& b : bursts) {
    if (b.arrivals.size() < 2) continue;
    for (const BurstDelays::Arrival& a : b.arrivals) {
      DIFFLOC_ASSERT(a.tree >= 0 && a.tree < static_cast<int>(trees.size()),
                     "a burst's arrival names one of the window's trees");
      used[a.tree] = true;
    }
    any = true;
  }
  if (!any) return out;
  const std::vector<CandidateSet> candidates = DelayCandidates(particles, trees, used, o.sigma_w);
  for (std::size_t i = 0; i < particles.size(); ++i)
    out[i] = DelayLog(i, particles.size(), candidates, bursts, o);
  return out;
}

}  // namespace

double ParticleFilter::DelayLogFactor(const Vec3& x, const std::vector<RayPathTree>& trees,
                                      const std::vector<BurstDelays>& bursts) const {
  return DelayLogs({x}, Prepare(trees, options_), bursts, options_).front();
}

std::vector<double> ParticleFilter::TreeScores(const Vec3& x,
                                               const std::vector<RayPathTree>& trees) const {
  std::vector<double> best;
  TreeExponents({x}, Prepare(trees, options_), options_.sigma_w, &best);
  for (double& b : best) b = std::exp(-b);
  return best;
}

double ParticleFilter::Weight(const Vec3& x, const std::vector<RayPathTree>& trees,
                              const std::vector<BurstDelays>& bursts) const {
  std::vector<double> best;
  const auto prepared = Prepare(trees, options_);
  TreeExponents({x}, prepared, options_.sigma_w, &best);
  return std::exp(LogWeights(best, 1, trees.size(), options_).front() +
                  DelayLogs({x}, prepared, bursts, options_).front());
}

FilterEstimate ParticleFilter::Update(const std::vector<RayPathTree>& trees, const Vec3& array,
                                      const std::vector<BurstDelays>& bursts,
                                      const ForwardWindow* forward) {
  const bool uses_forward = UsesForward(options_.likelihood);
  if (uses_forward && !forward)
    throw std::invalid_argument("ParticleFilter::Update: the forward likelihood needs a window");
  if (particles_.empty()) {
    particles_.resize(options_.N_p);
    for (Vec3& x : particles_) x = DrawNew(trees, array);
  }
  // 1. Move.
  for (Vec3& x : particles_) Move(&x, array);
  // 2. Weigh, in log space; the maximum is subtracted before exponentiating.
  std::vector<double> best;
  const auto prepared = Prepare(trees, options_);
  TreeExponents(particles_, prepared, options_.sigma_w, &best);
  std::vector<double> w = options_.likelihood == Likelihood::kForward
                              ? std::vector<double>(particles_.size(), 0.0)
                              : LogWeights(best, particles_.size(), trees.size(), options_);
  if (!bursts.empty() && options_.likelihood != Likelihood::kForward) {
    const std::vector<double> delay = DelayLogs(particles_, prepared, bursts, options_);
    for (std::size_t i = 0; i < w.size(); ++i) w[i] += delay[i];
  }
  if (uses_forward)
    for (std::size_t i = 0; i < w.size(); ++i) w[i] += forward->LogLikelihood(particles_[i]);
  double log_max = -std::numeric_limits<double>::infinity();
  for (double v : w) log_max = std::max(log_max, v);
  double total = 0;
  if (std::isfinite(log_max)) {
    for (double& v : w) {
      v = std::exp(v - log_max);
      total += v;
    }
  }
  DIFFLOC_ASSERT(std::isfinite(total), "weights are finite after subtracting the maximum");
  if (!(total > 0)) {
    std::fill(w.begin(), w.end(), 1.0 / w.size());  // nothing scored: every particle alike
  } else {
    for (double& v : w) v /= total;
  }
  // 3. Converge: weighted mean, covariance, its determinant and largest eigenvalue.
  FilterEstimate estimate;
  double sum_w2 = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    estimate.mean += w[i] * particles_[i];
    sum_w2 += w[i] * w[i];
  }
  estimate.ess = 1.0 / sum_w2;
  DIFFLOC_ASSERT(estimate.mean.allFinite(), "the weighted mean is finite");
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Vec3 r = particles_[i] - estimate.mean;
    cov += w[i] * r * r.transpose();
  }
  estimate.gv = cov.determinant();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(cov, Eigen::EigenvaluesOnly);
  estimate.axis_m = std::sqrt(std::max(0.0, eigen.eigenvalues().maxCoeff()));
  estimate.converged = options_.convergence == Convergence::kAxis
                           ? estimate.axis_m < options_.sigma_axis
                           : estimate.gv < options_.sigma_c;
  // 4. Resample (systematic), then replace a fraction by uniform particles.
  std::vector<Vec3> next;
  next.reserve(particles_.size());
  const double step = 1.0 / particles_.size();
  double u = std::uniform_real_distribution<double>(0.0, step)(rng_);
  double cumulative = w[0];
  std::size_t i = 0;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    while (u > cumulative && i + 1 < particles_.size()) cumulative += w[++i];
    next.push_back(particles_[i]);
    u += step;
  }
  particles_ = std::move(next);
  const int replace = static_cast<int>(std::round(options_.recovery_fraction * particles_.size()));
  std::uniform_int_distribution<std::size_t> pick(0, particles_.size() - 1);
  for (int k = 0; k < replace; ++k) particles_[pick(rng_)] = DrawNew(trees, array);
  return estimate;
}

}  // namespace diffloc
