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
#include "core/particle_weights.h"
#include "core/random_vec3.h"

namespace diffloc {

bool ParticleFilterOptions::IsValid(std::string* error) const {
  const OptionCheck c(error);
  return c.InRange("N_p", N_p, 1, 1e6) && c.Positive("sigma_m", sigma_m) &&
         c.Positive("sigma_w", sigma_w) && c.Positive("sigma_c", sigma_c) &&
         c.Positive("sigma_axis", sigma_axis) &&
         c.InRange("sigma_theta_deg", sigma_theta_deg, 0, 90, false, true) &&
         c.InRange("epsilon", epsilon, 0, 10) &&
         c.InRange("forward_weight", forward_weight, 0, 10, true) && c.NonNegative("r_0", r_0) &&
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
    const Vec3 x = foot + sigma * DrawVec3(gauss, rng_);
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
    const Vec3 next = *x + DrawVec3(motion, rng_);
    if (!box_.contains(next) || (next - array).norm() < options_.r_0) continue;
    if (caster_->Occluded(*x, next, 0.0) && !InFreeSpace(*caster_, next)) continue;
    *x = next;
    return;
  }
  if ((*x - array).norm() < options_.r_0) *x = DrawUniform(array);
}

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

namespace {

// Step 2's last part: log weights to normalised weights (the maximum subtracted before
// exponentiating); all alike when nothing scored.
std::vector<double> Normalised(std::vector<double> w) {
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
  return w;
}

// Step 3: the weighted mean, the covariance's determinant and largest eigenvalue, the ESS, and
// whether the cloud has converged by the options' test.
FilterEstimate Summarise(const std::vector<Vec3>& particles, const std::vector<double>& w,
                         const ParticleFilterOptions& options) {
  FilterEstimate estimate;
  double sum_w2 = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    estimate.mean += w[i] * particles[i];
    sum_w2 += w[i] * w[i];
  }
  estimate.ess = 1.0 / sum_w2;
  DIFFLOC_ASSERT(estimate.mean.allFinite(), "the weighted mean is finite");
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3 r = particles[i] - estimate.mean;
    cov += w[i] * r * r.transpose();
  }
  estimate.gv = cov.determinant();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(cov, Eigen::EigenvaluesOnly);
  estimate.axis_m = std::sqrt(std::max(0.0, eigen.eigenvalues().maxCoeff()));
  estimate.converged = options.convergence == Convergence::kAxis
                           ? estimate.axis_m < options.sigma_axis
                           : estimate.gv < options.sigma_c;
  return estimate;
}

}  // namespace

std::vector<double> ParticleFilter::Weigh(const std::vector<RayPathTree>& trees,
                                          const std::vector<BurstDelays>& bursts,
                                          const ForwardWindow* forward) const {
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
  if (UsesForward(options_.likelihood))
    for (std::size_t i = 0; i < w.size(); ++i)
      w[i] += options_.forward_weight * forward->LogLikelihood(particles_[i]);
  return w;
}

void ParticleFilter::Resample(const std::vector<double>& w, const std::vector<RayPathTree>& trees,
                              const Vec3& array) {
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
}

// DESIGN §5.2's four steps.
FilterEstimate ParticleFilter::Update(const std::vector<RayPathTree>& trees, const Vec3& array,
                                      const std::vector<BurstDelays>& bursts,
                                      const ForwardWindow* forward) {
  if (UsesForward(options_.likelihood) && !forward)
    throw std::invalid_argument("ParticleFilter::Update: the forward likelihood needs a window");
  if (particles_.empty()) {
    particles_.resize(options_.N_p);
    for (Vec3& x : particles_) x = DrawNew(trees, array);
  }
  for (Vec3& x : particles_) Move(&x, array);                               // 1. move
  const std::vector<double> w = Normalised(Weigh(trees, bursts, forward));  // 2. weigh
  const FilterEstimate estimate = Summarise(particles_, w, options_);       // 3. converge
  Resample(w, trees, array);  // 4. resample, then replace a fraction by new draws
  return estimate;
}

}  // namespace diffloc
