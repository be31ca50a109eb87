#include "sim/srp_phat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "core/option_check.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;

// How far a scan value kept up to date by differences may be from Scan's float sum: 28 float terms
// of magnitude below 2 round by at most about 28 · 2 · 2⁻²⁴ ≈ 3.3e-6 each way, three orders of
// magnitude inside this.
constexpr double kScanSlack = 1e-3;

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
  const std::size_t P = pairs_.size();
  const int M = options.frame * options.interpolation;
  lags_ = M;
  mask_ = (M & (M - 1)) == 0 ? M - 1 : -1;
  const std::size_t G = grid_.directions.size();
  lag_index_.resize(P * G);
  lag_fraction_.resize(P * G);
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t g = 0; g < G; ++g) {
      const double lag = baselines_[p].dot(grid_.directions[g]);
      const double floor = std::floor(lag);
      lag_index_[p * G + g] = Wrap(static_cast<int>(floor));
      lag_fraction_[p * G + g] = static_cast<float>(lag - floor);
    }
  reader_offsets_.assign(P, std::vector<int>(M + 1, 0));
  readers_.assign(P, std::vector<int>(G));
  reader_fractions_.resize(P);
  for (std::size_t p = 0; p < P; ++p) {
    std::vector<int>& offsets = reader_offsets_[p];
    for (std::size_t g = 0; g < G; ++g) ++offsets[lag_index_[p * G + g] + 1];
    for (int i = 0; i < M; ++i) offsets[i + 1] += offsets[i];
    std::vector<int> next(offsets.begin(), offsets.end() - 1);
    reader_fractions_[p].resize(G);
    for (std::size_t g = 0; g < G; ++g) {
      const int k = next[lag_index_[p * G + g]]++;
      readers_[p][k] = static_cast<int>(g);
      reader_fractions_[p][k] = lag_fraction_[p * G + g];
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
  correlations_.assign(P, std::vector<float>(M + 1, 0.0f));
}

SrpPhat::~SrpPhat() = default;

double SrpPhat::CorrelationAt(std::size_t p, double lag) const {
  const double floor = std::floor(lag);
  return Correlation(p, Wrap(static_cast<int>(floor)), static_cast<float>(lag - floor));
}

double SrpPhat::Response(const Vec3& u) const {
  double sum = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) sum += CorrelationAt(p, baselines_[p].dot(u));
  return sum;
}

double SrpPhat::EnergyAt(const Vec3& u) const {
  return std::clamp(Response(u) / static_cast<double>(pairs_.size()), 0.0, 1.0);
}

float SrpPhat::ScanAt(std::size_t g) const {
  const std::size_t G = grid_.directions.size();
  float sum = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p)
    sum += Correlation(p, lag_index_[p * G + g], lag_fraction_[p * G + g]);
  return sum;
}

void SrpPhat::Scan(std::vector<double>* out) const {
  // Pair by pair over every grid point: one correlation at a time stays in the cache. Each
  // point's float sum takes its terms in ScanAt's order, so the values are ScanAt's, bit for bit.
  const std::size_t G = grid_.directions.size();
  std::vector<float> sums(G, 0.0f);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const float* r = correlations_[p].data();
    const int* index = &lag_index_[p * G];
    const float* fraction = &lag_fraction_[p * G];
    for (std::size_t g = 0; g < G; ++g) {
      const float r0 = r[index[g]], r1 = r[index[g] + 1];
      sums[g] += r0 + fraction[g] * (r1 - r0);
    }
  }
  out->assign(sums.begin(), sums.end());
}

std::size_t SrpPhat::ExactArgmax(const std::vector<double>& approximate) const {
  const double top = *std::max_element(approximate.begin(), approximate.end());
  std::size_t best = 0;
  float best_value = -std::numeric_limits<float>::infinity();
  for (std::size_t g = 0; g < approximate.size(); ++g) {
    if (approximate[g] < top - 2 * kScanSlack) continue;
    const float value = ScanAt(g);
    if (value > best_value) {  // strictly: the first of equals, as std::max_element
      best_value = value;
      best = g;
    }
  }
  return best;
}

void SrpPhat::SuppressPeak(const Vec3& u, std::vector<double>* approximate) {
  const std::size_t P = pairs_.size();
  const int M = lags_;
  const int width =
      static_cast<int>(std::ceil(options_.suppression_samples * options_.interpolation));
  for (std::size_t p = 0; p < P; ++p) {
    std::vector<float>& r = correlations_[p];
    const int centre_lag = static_cast<int>(std::lround(baselines_[p].dot(u)));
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
          (*approximate)[readers_[p][k]] +=
              static_cast<double>(n0 + f * (n1 - n0)) - static_cast<double>(r0 + f * (r1 - r0));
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

void SrpPhat::Correlate(const Channels& channels, long long end) {
  const int N = options_.frame;
  if (static_cast<int>(channels.size()) != array_.size())
    throw InputError("srp-phat: " + std::to_string(channels.size()) + " channels for " +
                     std::to_string(array_.size()) + " microphones");
  std::vector<double> frame(N);
  for (int m = 0; m < array_.size(); ++m) {
    const std::vector<double>& x = channels[m];
    for (int n = 0; n < N; ++n) {
      const long long i = end - N + n;
      frame[n] = (i >= 0 && i < static_cast<long long>(x.size())) ? x[i] * window_[n] : 0.0;
    }
    frame_fft_->Forward(frame, &spectra_[m]);
  }
  const int M = lag_fft_->size();
  std::vector<std::complex<double>> cross(lag_fft_->bins());
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    std::fill(cross.begin(), cross.end(), std::complex<double>(0, 0));
    const auto& Xi = spectra_[pairs_[p].first];
    const auto& Xj = spectra_[pairs_[p].second];
    // Σ_k |C_k|^(1−β): the peak, times M / 2, of one coherent plane wave's correlation.
    double weight = 0;
    for (int k = kmin_; k <= kmax_; ++k) {
      const std::complex<double> c = Xi[k] * std::conj(Xj[k]);
      const double a2 = std::norm(c);
      if (!(a2 > 1e-60)) continue;
      if (options_.phat_beta == 1.0) {
        cross[k] = c / std::sqrt(a2);
      } else {
        const double kept = std::pow(a2, 0.5 * (1 - options_.phat_beta));  // |C_k|^(1−β)
        cross[k] = c * (kept / std::sqrt(a2));
        weight += kept;
      }
    }
    const double scale = options_.phat_beta == 1.0 ? normalisation_
                         : weight > 0              ? M / (2.0 * weight)
                                                   : 0.0;
    lag_fft_->Inverse(cross, scale, correlations_[p].data());
    correlations_[p][M] = correlations_[p][0];
  }
}

std::vector<double> SrpPhat::ResponsesAt(const Channels& channels, long long end,
                                         const std::vector<Vec3>& directions) {
  Correlate(channels, end);
  std::vector<double> out;
  for (const Vec3& u : directions) out.push_back(EnergyAt(u));
  return out;
}

double SrpPhat::RingMean(const Vec3& u, const Vec3& e1, const Vec3& e2, double alpha) const {
  // Eight directions α from u, every 45° around it.
  constexpr double r = 0.70710678118654752;
  static constexpr double kCos[8] = {1, r, 0, -r, -1, -r, 0, r};
  static constexpr double kSin[8] = {0, r, 1, r, 0, -r, -1, -r};
  const Vec3 axis = std::cos(alpha) * u;
  const double s = std::sin(alpha);
  double sum = 0;
  for (int k = 0; k < 8; ++k) sum += Response(axis + s * (kCos[k] * e1 + kSin[k] * e2));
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
  Correlate(channels, end);

  std::vector<ObservedDirection> found;
  std::vector<double> scan, tangents;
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
      for (int a = -n; a <= n; ++a)
        for (int b = -n; b <= n; ++b) {
          if (a == 0 && b == 0) continue;
          const Vec3 v = (centre + tangents[a + n] * e1 + tangents[b + n] * e2).normalized();
          const double pv = Response(v);
          if (pv > power) {
            power = pv;
            u = v;
          }
        }
    }
    found.emplace_back(u, std::clamp(power / pairs, 0.0, 1.0));
    // The last peak, below stop_below, is reported without its spread: it is not looked at.
    if (found.back().energy < stop_below) break;
    if (d == 0) {  // the frame's baseline: the median of its first scan
      std::vector<double> sorted = scan;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      median = sorted[sorted.size() / 2];
    }
    found.back().spread_deg = std::min(90.0, PeakSpreadDeg(u, power, median));
    // Suppress this peak's main lobe in every pair (the scan kept up to date while another
    // peak is to come).
    SuppressPeak(u, d + 1 < options_.max_directions ? &scan : nullptr);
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
