#include "core/particle_filter.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "core/free_space.h"

namespace diffloc {

bool ParticleFilterOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) { return InvalidBecause(error, why); };
  if (N_p < 1 || N_p > 1000000) return fail("N_p must be in [1, 1e6]");
  for (double v : {sigma_m, sigma_w, sigma_c})
    if (!std::isfinite(v) || !(v > 0)) return fail("sigma_m, sigma_w and sigma_c must be positive");
  if (!std::isfinite(sigma_theta_deg) || sigma_theta_deg < 0 || sigma_theta_deg >= 90)
    return fail("sigma_theta must be in [0, 90) degrees");
  if (!std::isfinite(r_0) || r_0 < 0) return fail("r_0 must be non-negative");
  if (!std::isfinite(recovery_fraction) || recovery_fraction < 0 || recovery_fraction > 1)
    return fail("recovery_fraction must be in [0, 1]");
  if (!std::isfinite(box_margin) || box_margin < 0) return fail("box_margin must be non-negative");
  return true;
}

ParticleFilter::ParticleFilter(const Box3& bounds, const RayCaster& caster,
                               const ParticleFilterOptions& options, std::uint64_t seed)
    : caster_(caster),
      options_(options),
      tan_sigma_theta_(std::tan(options.sigma_theta_deg * std::numbers::pi / 180.0)),
      rng_(seed) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("particle filter options: " + why);
  box_ = Box3(bounds.min() + Vec3::Constant(options.box_margin),
              bounds.max() - Vec3::Constant(options.box_margin));
  if (box_.isEmpty() || !(box_.sizes().minCoeff() > 0))
    throw InputError("particle filter: the mesh's bounds are too small for the particles");
}

Vec3 ParticleFilter::DrawUniform(const Vec3& array) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 x;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    for (int k = 0; k < 3; ++k) x[k] = box_.min()[k] + u(rng_) * box_.sizes()[k];
    if ((x - array).norm() >= options_.r_0 && InFreeSpace(caster_, x)) return x;
  }
  return x;  // a mesh with (almost) no free space: keep the last draw rather than hang
}

void ParticleFilter::KeepAwayFromArray(Vec3* x, const Vec3& array) const {
  const Vec3 r = *x - array;
  const double d = r.norm();
  if (d < options_.r_0) *x = array + (d > 1e-9 ? Vec3(r / d) : Vec3::UnitX()) * options_.r_0;
  for (int k = 0; k < 3; ++k) (*x)[k] = std::clamp((*x)[k], box_.min()[k], box_.max()[k]);
}

namespace {

// A segment prepared for the weight: origin, direction, 1/|d|², |d|, the path length at its origin.
struct PreparedSegment {
  Vec3 origin, d;
  double inv_len2, len, start_length;
};

std::vector<std::vector<PreparedSegment>> Prepare(const std::vector<RayPathTree>& trees) {
  std::vector<std::vector<PreparedSegment>> out(trees.size());
  for (std::size_t n = 0; n < trees.size(); ++n)
    for (const RaySegment& s : trees[n].segments) {
      const Vec3 d = s.end - s.origin;
      const double len2 = d.squaredNorm();
      out[n].push_back({s.origin, d, len2 > 0 ? 1.0 / len2 : 0.0, std::sqrt(len2), s.start_length});
    }
  return out;
}

// w_i = Σ_n max_s exp(−dist²/(2σ(ℓ)²)) = Σ_n exp(−min_s dist²/(2σ(ℓ)²)) for every particle: one
// exp per tree and particle. Computed segment by segment over particle coordinates stored apart
// (x, y, z arrays), which the compiler turns into vector instructions; built for AVX2 and for the
// baseline, chosen at run time (GCC function multiversioning).
__attribute__((target_clones("avx2", "default"))) void PreparedWeights(
    const std::vector<Vec3>& particles, const std::vector<std::vector<PreparedSegment>>& trees,
    double sigma_w, double tan_sigma_theta, std::vector<double>* weights) {
  const std::size_t n = particles.size();
  std::vector<double> px(n), py(n), pz(n), best(n);
  for (std::size_t i = 0; i < n; ++i) {
    px[i] = particles[i].x();
    py[i] = particles[i].y();
    pz[i] = particles[i].z();
  }
  weights->assign(n, 0.0);
  for (const auto& tree : trees) {
    std::fill(best.begin(), best.end(), std::numeric_limits<double>::infinity());
    for (const PreparedSegment& s : tree) {
      const double ox = s.origin.x(), oy = s.origin.y(), oz = s.origin.z();
      const double dx = s.d.x(), dy = s.d.y(), dz = s.d.z();
      const double inv_len2 = s.inv_len2;
      const double sigma0 = sigma_w + s.start_length * tan_sigma_theta;
      const double sigma_slope = s.len * tan_sigma_theta;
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
    for (std::size_t i = 0; i < n; ++i)
      if (best[i] < 700) (*weights)[i] += std::exp(-best[i]);
  }
}

}  // namespace

double ParticleFilter::Weight(const Vec3& x, const std::vector<RayPathTree>& trees) const {
  std::vector<double> w;
  PreparedWeights({x}, Prepare(trees), options_.sigma_w, tan_sigma_theta_, &w);
  return w.front();
}

FilterEstimate ParticleFilter::Update(const std::vector<RayPathTree>& trees, const Vec3& array) {
  if (particles_.empty()) {
    particles_.resize(options_.N_p);
    for (Vec3& x : particles_) x = DrawUniform(array);
  }
  // 1. Move.
  std::normal_distribution<double> motion(0.0, options_.sigma_m);
  for (Vec3& x : particles_) {
    x += Vec3(motion(rng_), motion(rng_), motion(rng_));
    KeepAwayFromArray(&x, array);
  }
  // 2. Weigh.
  const auto prepared = Prepare(trees);
  std::vector<double> w;
  PreparedWeights(particles_, prepared, options_.sigma_w, tan_sigma_theta_, &w);
  double total = 0;
  for (double x : w) total += x;
  if (!(total > 0)) {
    std::fill(w.begin(), w.end(), 1.0 / w.size());
  } else {
    for (double& x : w) x /= total;
  }
  // 3. Converge: weighted mean, covariance, generalized variance.
  FilterEstimate estimate;
  for (std::size_t i = 0; i < particles_.size(); ++i) estimate.mean += w[i] * particles_[i];
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Vec3 r = particles_[i] - estimate.mean;
    cov += w[i] * r * r.transpose();
  }
  estimate.gv = cov.determinant();
  estimate.converged = estimate.gv < options_.sigma_c;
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
  for (int k = 0; k < replace; ++k) particles_[pick(rng_)] = DrawUniform(array);
  return estimate;
}

}  // namespace diffloc
