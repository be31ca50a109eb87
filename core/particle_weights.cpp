#include "core/particle_weights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/check.h"

namespace diffloc {
namespace {

// The segments of one tree that could explain a particle, for the delay term (DESIGN §5.5): the
// kCandidates best by exponent e = dist²/(2σ(ℓ)²), each with the path length ℓ = the length
// from the array to the segment's origin plus the straight line from there to the particle: the
// path bends where the segment begins (at the array, a reflection or an edge), not at the foot.
// DESIGN's "to the foot, plus the distance to x" adds the perpendicular offset to the length —
// 1.5 ms at 0.5 m off a diffraction ray — and measured worse on three scenes of four
// (docs/decisions/2026-12-24-delay-path-length.md).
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

}  // namespace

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

}  // namespace diffloc
