#include "sim/srp_phat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "core/float_median.h"
#include "core/option_check.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

bool SrpPhatOptions::IsValid(std::string* error) const {
  // Named as in a scenario's frontend.srp (hop and max_directions come from frontend's hop_s and
  // max_directions).
  const OptionCheck c(error);
  return c.PowerOfTwo("frame", frame, 64, 8192) && c.InRange("hop", hop, 1, frame) &&
         c.InRange("max_directions", max_directions, 1, 16) &&
         c.InRange("grid_level", grid_level, 1, 6) && c.Band(min_frequency_hz, max_frequency_hz) &&
         c.InRange("interpolation", interpolation, 1, 16) &&
         c.InRange("suppression_samples", suppression_samples, 0, 64) &&
         c.InRange("refine_radius_deg", refine_radius_deg, 0, 20) &&
         c.Positive("refine_step_deg", refine_step_deg) &&
         c.Positive("speed_of_sound", speed_of_sound) &&
         c.InRange("tukey_alpha", tukey_alpha, 0, 1, true) &&
         c.InRange("phat_beta", phat_beta, 0, 1);
}

SrpPhat::SrpPhat(const MicArray& array, double sample_rate_hz, const SrpPhatOptions& options)
    : array_(array), fs_(sample_rate_hz), options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("srp-phat: " + why);
  if (!array.IsValid(&why)) throw InputError("microphone array: " + why);
  if (!(sample_rate_hz > 0)) throw InputError("srp-phat: sample rate must be positive");
  grid_ = SphereGrid::Icosahedral(options.grid_level);
  const double scale = fs_ * options.interpolation / options.speed_of_sound;
  for (int i = 0; i < array.size(); ++i)
    for (int j = i + 1; j < array.size(); ++j) {
      pairs_.push_back({i, j});
      baselines_.push_back((array.positions[j] - array.positions[i]) * scale);
    }
  // Pairs with the same baseline (a cube's parallel edges) read the same lags in every direction:
  // their correlations are summed once per frame, and the scan reads each group's sum.
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto same = std::find(group_baselines_.begin(), group_baselines_.end(), baselines_[p]);
    if (same == group_baselines_.end()) {
      group_baselines_.push_back(baselines_[p]);
      group_pairs_.push_back({static_cast<int>(p)});
    } else {
      group_pairs_[same - group_baselines_.begin()].push_back(static_cast<int>(p));
    }
  }
  const std::size_t P = group_baselines_.size();
  // How far a scan value kept up to date by differences may be from Scan's float sum. Every pair's
  // |R| ≤ 1 (the normalisation), so Scan's P group terms sum in float partial sums below the
  // number of pairs n: it rounds by less than P · n · 2⁻²⁴ each way. Each suppression changes each
  // point's P terms, each change taken in float on values below its group's size: less than
  // 4 · n · 2⁻²⁴ per suppression. Four times that bound, and at least 1e-3 (the cube: 4e-5).
  const double n_pairs = static_cast<double>(pairs_.size());
  const double bound =
      (static_cast<double>(P) * n_pairs + 4 * n_pairs * (options.max_directions - 1)) *
      std::ldexp(1.0, -24);
  scan_slack_ = std::max(1e-3, 4 * bound);
  const int M = options.frame * options.interpolation;
  lags_ = M;
  mask_ = (M & (M - 1)) == 0 ? M - 1 : -1;
  const std::size_t G = grid_.directions.size();
  // Per [group][grid point]: the interpolated-sample index below the group's delay (wrapped into
  // the circular correlation) and the fraction towards the next one.
  std::vector<int> lag_index(P * G);
  std::vector<float> lag_fraction(P * G);
  reads_.resize(G * P);
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t g = 0; g < G; ++g) {
      const double lag = group_baselines_[p].dot(grid_.directions[g]);
      const double floor = std::floor(lag);
      lag_index[p * G + g] = Wrap(static_cast<int>(floor));
      lag_fraction[p * G + g] = static_cast<float>(lag - floor);
      reads_[g * P + p] = {static_cast<int>(p) * (M + 1) + lag_index[p * G + g],
                           lag_fraction[p * G + g]};
    }
  reader_offsets_.assign(P, std::vector<int>(M + 1, 0));
  readers_.assign(P, std::vector<int>(G));
  reader_fractions_.resize(P);
  for (std::size_t p = 0; p < P; ++p) {
    std::vector<int>& offsets = reader_offsets_[p];
    for (std::size_t g = 0; g < G; ++g) ++offsets[lag_index[p * G + g] + 1];
    for (int i = 0; i < M; ++i) offsets[i + 1] += offsets[i];
    std::vector<int> next(offsets.begin(), offsets.end() - 1);
    reader_fractions_[p].resize(G);
    for (std::size_t g = 0; g < G; ++g) {
      const int k = next[lag_index[p * G + g]]++;
      readers_[p][k] = static_cast<int>(g);
      reader_fractions_[p][k] = lag_fraction[p * G + g];
    }
  }
  const int N = options.frame;
  kmin_ = std::max(1, static_cast<int>(std::ceil(options.min_frequency_hz * N / fs_)));
  kmax_ = std::min(N / 2 - 1, static_cast<int>(std::floor(options.max_frequency_hz * N / fs_)));
  if (kmax_ < kmin_) throw InputError("srp-phat: no frequency bin between the limits");
  // A coherent pair has |C_k| = 1 in every used bin: the inverse transform peaks at 2K / M.
  normalisation_ = static_cast<double>(M) / (2.0 * (kmax_ - kmin_ + 1));
  frame_fft_ = std::make_unique<RealFft>(N);
  lag_fft_ = std::make_unique<RealFft>(M);
  window_.resize(N);
  // Tukey: cosine tapers over α·N/2 samples at each end, 1 between; α = 1 is the Hann window.
  const double taper = options.tukey_alpha * N / 2.0;
  for (int n = 0; n < N; ++n) {
    const double edge = std::min<double>(n, N - n);
    window_[n] = edge >= taper ? 1.0 : 0.5 - 0.5 * std::cos(kPi * edge / taper);
  }
  spectra_.resize(array.size());
  correlations_.assign(P * (M + 1), 0.0f);
  pair_correlations_.assign(pairs_.size(), std::vector<float>(M + 1, 0.0f));
  band_.resize(kmax_ - kmin_ + 1);
  units_.assign(array.size(), std::vector<std::complex<double>>(band_.size()));
  powers_.assign(array.size(), std::vector<double>(band_.size()));
  group_band_.resize(kmax_ - kmin_ + 1);
  // A unit direction reads lags within ±|b_p| and the next one up; GccPhat steps one lag beyond
  // each side and interpolates: ⌈|b_p|⌉ + 2 covers both.
  for (const Vec3& b : baselines_) reach_lags_.push_back(static_cast<int>(std::ceil(b.norm())) + 2);
}

SrpPhat::~SrpPhat() = default;

void SrpPhat::Responses(const Vec3* u, std::size_t n, double* out) const {
  // Group by group over the directions: each sum takes its terms in group order, as one
  // direction's would, but no sum waits on the one before it.
  std::fill(out, out + n, 0.0);
  for (std::size_t q = 0; q < group_baselines_.size(); ++q) {
    const Vec3 b = group_baselines_[q];
    const float* r = &correlations_[q * (lags_ + 1)];
    for (std::size_t i = 0; i < n; ++i) {
      const double lag = b.dot(u[i]), floor = std::floor(lag);
      out[i] += Lerp(r, Wrap(static_cast<int>(floor)), static_cast<float>(lag - floor));
    }
  }
}

float SrpPhat::ScanAt(std::size_t g) const {
  const std::size_t Q = group_baselines_.size();
  const LagRead* read = &reads_[g * Q];
  float sum = 0;
  for (std::size_t q = 0; q < Q; ++q)
    sum += Lerp(correlations_.data(), read[q].offset, read[q].fraction);
  return sum;
}

void SrpPhat::Scan(std::vector<double>* out) const {
  // Point by point, as ScanAt (so bit for bit ScanAt's): the reads of one point lie together,
  // and the groups' correlations (the lags near 0 that directions read) stay in the cache.
  const std::size_t G = grid_.directions.size();
  out->resize(G);
  for (std::size_t g = 0; g < G; ++g) (*out)[g] = ScanAt(g);
}

std::size_t SrpPhat::ExactArgmax(const std::vector<double>& approximate) {
  // One pass: the points within 2·scan_slack_ of the largest value so far are kept (a point
  // dropped then is below the final maximum by more), and summed again exactly at the end.
  double top = -std::numeric_limits<double>::infinity();
  std::vector<std::size_t>& near = near_top_;
  near.clear();
  for (std::size_t g = 0; g < approximate.size(); ++g) {
    const double a = approximate[g];
    if (a < top - 2 * scan_slack_) continue;
    if (a > top) {
      top = a;
      std::size_t kept = 0;
      for (const std::size_t h : near)
        if (approximate[h] >= top - 2 * scan_slack_) near[kept++] = h;
      near.resize(kept);
    }
    near.push_back(g);
  }
  std::size_t best = 0;
  float best_value = -std::numeric_limits<float>::infinity();
  for (const std::size_t g : near) {  // in index order
    const float value = ScanAt(g);
    if (value > best_value) {  // strictly: the first of equals, as std::max_element
      best_value = value;
      best = g;
    }
  }
  return best;
}

void SrpPhat::SuppressPeak(const Vec3& u, std::vector<double>* approximate) {
  const std::size_t P = group_baselines_.size();
  const int M = lags_;
  const int width =
      static_cast<int>(std::ceil(options_.suppression_samples * options_.interpolation));
  for (std::size_t p = 0; p < P; ++p) {
    float* r = &correlations_[p * (M + 1)];
    const int centre_lag = static_cast<int>(std::lround(group_baselines_[p].dot(u)));
    // The grid points reading a zeroed lag i read it as index i or index i − 1: those of the
    // indices from centre − width − 1 to centre + width, each taken once.
    const int first = std::max(centre_lag - width - 1, centre_lag + width - M + 1);
    if (approximate && 2 * width + 2 <= M) {
      // Each reader's term changes from the lerp of (r[i], r[i + 1]) to that of the same with the
      // zeroed lags at 0.
      const auto zeroed = [&](int lag) { return std::abs(lag - centre_lag) <= width; };
      for (int i = first; i <= centre_lag + width; ++i) {
        const int index = Wrap(i);
        const float r0 = r[index], r1 = r[index + 1];
        const float n0 = zeroed(i) ? 0.0f : r0, n1 = zeroed(i + 1) ? 0.0f : r1;
        for (int k = reader_offsets_[p][index]; k < reader_offsets_[p][index + 1]; ++k) {
          const float f = reader_fractions_[p][k];
          (*approximate)[readers_[p][k]] += (n0 - r0) + f * ((n1 - n0) - (r1 - r0));
        }
      }
    }
    for (int o = -width; o <= width; ++o) {
      const int i = Wrap(centre_lag + o);
      r[i] = 0.0f;
      if (i == 0) r[M] = 0.0f;
    }
  }
  // A main lobe wider than the correlation itself (extreme settings): summed again.
  if (approximate && 2 * width + 2 > M) Scan(approximate);
}

std::vector<ObservedDirection> SrpPhat::Hop(const Channels& channels, long long h) {
  return FrameEndingAt(channels, (h + 1) * options_.hop);
}

std::vector<double> SrpPhat::ResponsesAt(const Channels& channels, long long end,
                                         const std::vector<Vec3>& directions) {
  CorrelateGroups(channels, end);
  std::vector<double> out(directions.size());
  Responses(directions.data(), directions.size(), out.data());
  for (double& e : out) e = std::clamp(e / static_cast<double>(pairs_.size()), 0.0, 1.0);
  return out;
}

double SrpPhat::RingMean(const Vec3& u, const Vec3& e1, const Vec3& e2, double alpha) const {
  // Eight directions α from u, every 45° around it.
  constexpr double r = 0.70710678118654752;
  static constexpr double kCos[8] = {1, r, 0, -r, -1, -r, 0, r};
  static constexpr double kSin[8] = {0, r, 1, r, 0, -r, -1, -r};
  const Vec3 axis = std::cos(alpha) * u;
  const double s = std::sin(alpha);
  Vec3 ring[8];
  for (int k = 0; k < 8; ++k) ring[k] = axis + s * (kCos[k] * e1 + kSin[k] * e2);
  double responses[8];
  Responses(ring, 8, responses);
  double sum = 0;
  for (int k = 0; k < 8; ++k) sum += responses[k];
  return sum / 8;
}

double SrpPhat::PeakSpreadDeg(const Vec3& u, double power, double baseline) const {
  constexpr double kDeg = kPi / 180.0;
  const double half = 0.5 * (power + baseline);
  const Vec3 e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  // Bracket the first fall below `half`: rings at 2°, 4°, 8°, … up to 60°, inside the last ring
  // above it (0° is the peak itself) ...
  double inner = 0, inner_mean = power, outer = 0, outer_mean = 0;
  for (double alpha : {2.0, 4.0, 8.0, 16.0, 32.0, 60.0}) {
    const double mean = RingMean(u, e1, e2, alpha * kDeg);
    if (mean <= half) {
      outer = alpha;
      outer_mean = mean;
      break;
    }
    inner = alpha;
    inner_mean = mean;
  }
  const double kSigmaPerHwhm = 1.0 / std::sqrt(2 * std::log(2.0));
  if (outer == 0) return 60.0 * kSigmaPerHwhm;
  // ... then halve the bracket down to 1° and interpolate linearly inside it.
  while (outer - inner > 1.0) {
    const double mid = 0.5 * (inner + outer);
    const double mean = RingMean(u, e1, e2, mid * kDeg);
    (mean <= half ? outer : inner) = mid;
    (mean <= half ? outer_mean : inner_mean) = mean;
  }
  const double hwhm =
      inner + (outer - inner) * (inner_mean - half) / std::max(inner_mean - outer_mean, 1e-12);
  return std::max(hwhm, 0.01) * kSigmaPerHwhm;
}

std::vector<ObservedDirection> SrpPhat::FrameEndingAt(const Channels& channels, long long end,
                                                      double stop_below) {
  CorrelateGroups(channels, end);

  std::vector<ObservedDirection> found;
  std::vector<double> scan, tangents, responses;
  std::vector<Vec3> local;
  const double radius = options_.refine_radius_deg * kPi / 180.0;
  const double step = options_.refine_step_deg * kPi / 180.0;
  const double pairs = static_cast<double>(pairs_.size());
  double median = 0;
  Scan(&scan);  // after each peak's suppression it is updated, not summed again
  for (int d = 0; d < options_.max_directions; ++d) {
    const std::size_t best =
        d == 0 ? std::max_element(scan.begin(), scan.end()) - scan.begin() : ExactArgmax(scan);
    // Refine around the coarse peak on tangent-plane grids: ±refine_radius at 4 refine_steps
    // (±4° at 2° by default), then ±4 refine_steps at one refine_step (±2° at 0.5°) around the
    // best of those.
    Vec3 u = grid_.directions[best];
    double power = ScanAt(best);
    for (const auto& [half, spacing] : {std::pair{radius, step * 4}, std::pair{step * 4, step}}) {
      const Vec3 centre = u;
      const Vec3 e1 = centre.unitOrthogonal(), e2 = centre.cross(e1);
      const int n = static_cast<int>(std::floor(half / spacing + 1e-9));
      tangents.resize(2 * n + 1);
      for (int a = -n; a <= n; ++a) tangents[a + n] = std::tan(a * spacing);
      local.clear();
      for (int a = -n; a <= n; ++a)
        for (int b = -n; b <= n; ++b)
          if (a != 0 || b != 0)
            local.push_back((centre + tangents[a + n] * e1 + tangents[b + n] * e2).normalized());
      responses.resize(local.size());
      Responses(local.data(), local.size(), responses.data());
      for (std::size_t i = 0; i < local.size(); ++i)
        if (responses[i] > power) {
          power = responses[i];
          u = local[i];
        }
    }
    found.emplace_back(u, std::clamp(power / pairs, 0.0, 1.0));
    // The last peak, below stop_below, is reported without its spread: it is not looked at.
    if (found.back().energy < stop_below) break;
    if (d == 0) {  // the frame's baseline: the median of its first scan
      median = MedianOfFloats(scan);
    }
    found.back().spread_deg = std::min(90.0, PeakSpreadDeg(u, power, median));
    // Suppress this peak's main lobe in every group, the scan kept up to date, if another peak is
    // to come.
    if (d + 1 < options_.max_directions) SuppressPeak(u, &scan);
  }
  return found;
}

std::vector<OdasFrame> SrpPhat::Process(const Channels& channels) {
  std::vector<OdasFrame> frames;
  if (channels.empty()) return frames;
  const long long hops = static_cast<long long>(channels.front().size()) / options_.hop;
  frames.reserve(hops);
  for (long long h = 0; h < hops; ++h) frames.push_back({h, Hop(channels, h)});
  return frames;
}

}  // namespace diffloc
