#include "sim/beam_arrival_timer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/check.h"

namespace diffloc {

BeamArrivalTimer::BeamArrivalTimer(const MicArray& array, double sample_rate_hz,
                                   double min_frequency_hz, double max_frequency_hz,
                                   double speed_of_sound, double smooth_ms)
    : array_(array),
      fs_(sample_rate_hz),
      min_hz_(min_frequency_hz),
      max_hz_(max_frequency_hz),
      c_(speed_of_sound),
      smooth_(std::max(1, static_cast<int>(std::lround(smooth_ms * 1e-3 * sample_rate_hz)))) {
  DIFFLOC_ASSERT(smooth_ms > 0 && min_frequency_hz >= 0 && max_frequency_hz > min_frequency_hz,
                 "the onset options were checked");
}

BeamArrivalTimer::~BeamArrivalTimer() = default;

void BeamArrivalTimer::Load(const Channels& channels, long long begin, long long end) {
  DIFFLOC_ASSERT(end > begin && static_cast<int>(channels.size()) == array_.size(),
                 "a segment of the array's channels");
  begin_ = begin;
  length_ = end - begin;
  // Twice the segment, so that the alignment's circular shifts (at most the array's transit
  // time) wrap into zeros, not into the other end of the segment.
  const int n = RealFft::NextPowerOfTwo(static_cast<int>(2 * length_));
  if (!fft_ || fft_->size() != n) fft_ = std::make_unique<RealFft>(n);
  spectra_.assign(channels.size(), {});
  std::vector<double> x(static_cast<std::size_t>(length_));
  for (std::size_t m = 0; m < channels.size(); ++m) {
    const std::vector<double>& ch = channels[m];
    for (long long i = 0; i < length_; ++i) {
      const long long s = begin + i;
      x[i] = s >= 0 && s < static_cast<long long>(ch.size()) ? ch[s] : 0.0;
    }
    fft_->Forward(x, &spectra_[m]);
  }
  // One whitening filter for every channel keeps their relative phases and levels. The power it
  // divides by is averaged over kWhiteningHz: a filter that followed every ripple of one
  // segment's spectrum would ring for the whole segment and smear a strong sound's power to
  // before its arrival; one as smooth as 1 kHz is about a millisecond long.
  constexpr double kWhiteningHz = 1000.0;
  const int bins = fft_->bins();
  std::vector<double> prefix(static_cast<std::size_t>(bins) + 1, 0.0);
  for (int k = 0; k < bins; ++k) {
    double power = 0;
    for (const auto& X : spectra_) power += std::norm(X[k]);
    prefix[k + 1] = prefix[k] + power / spectra_.size();
  }
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * kWhiteningHz * n / fs_)));
  std::vector<double> w(bins, 0.0);
  for (int k = 0; k < bins; ++k) {
    const double f = k * fs_ / n;
    if (f < min_hz_ || f > max_hz_) continue;
    const int lo = std::max(0, k - half), hi = std::min(bins, k + half + 1);
    const double power = (prefix[hi] - prefix[lo]) / (hi - lo);
    if (power > 0) w[k] = 1.0 / std::sqrt(power);
  }
  for (auto& X : spectra_)
    for (int k = 0; k < bins; ++k) X[k] *= w[k];
}

std::vector<std::vector<double>> BeamArrivalTimer::Aligned(const Vec3& u) const {
  DIFFLOC_ASSERT(fft_ != nullptr, "Load before Power, LeadingEdge or BeamLag");
  const int n = fft_->size();
  std::vector<std::vector<double>> aligned(array_.size());
  std::vector<std::complex<double>> Y(fft_->bins());
  for (int m = 0; m < array_.size(); ++m) {
    // Delaying channel m by p_m·u/c: what came from u lines up with the array's centre.
    const double delay = array_.positions[m].dot(u) / c_ * fs_;
    ApplyLinearPhase(spectra_[m].data(), 2 * std::numbers::pi * delay / n, &Y);
    fft_->Inverse(Y, &aligned[m]);
    aligned[m].resize(static_cast<std::size_t>(length_));
  }
  return aligned;
}

std::vector<double> BeamArrivalTimer::Power(const Vec3& u) const {
  std::vector<double> sum(static_cast<std::size_t>(length_), 0.0), squares = sum;
  for (const std::vector<double>& a : Aligned(u))
    for (long long i = 0; i < length_; ++i) {
      sum[i] += a[i];
      squares[i] += a[i] * a[i];
    }
  // ½[(Σ a)² − Σ a²], then a centred moving average over smooth_ samples.
  std::vector<double> p(sum.size()), prefix(sum.size() + 1, 0.0);
  for (std::size_t i = 0; i < sum.size(); ++i) {
    p[i] = 0.5 * (sum[i] * sum[i] - squares[i]);
    prefix[i + 1] = prefix[i] + p[i];
  }
  const long long half = smooth_ / 2;
  for (long long i = 0; i < length_; ++i) {
    const long long lo = std::max(0LL, i - half), hi = std::min(length_, lo + smooth_);
    p[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return p;
}

std::optional<long long> BeamArrivalTimer::LeadingEdge(const Vec3& u, long long from,
                                                       long long to) const {
  const long long lo = std::max(from, begin_) - begin_;
  const long long hi = std::min(to, begin_ + length_) - begin_;
  constexpr long long kMinSide = 4;  // samples on each side of the step
  if (hi - lo < 2 * kMinSide) return std::nullopt;
  const std::vector<double> p = Power(u);
  std::vector<double> prefix(static_cast<std::size_t>(hi - lo + 1), 0.0);
  for (long long i = lo; i < hi; ++i) prefix[i - lo + 1] = prefix[i - lo] + p[i];
  const double total = prefix.back();
  const long long n = hi - lo;
  // The two-level least-squares fit: the split k maximising k (n − k) (mean_after − mean_before)²
  // among the splits with a rise.
  long long split = -1;
  double best_score = 0, level_before = 0, level_after = 0;
  for (long long k = kMinSide; k <= n - kMinSide; ++k) {
    const double before = prefix[k] / k, after = (total - prefix[k]) / (n - k);
    if (!(after > before)) continue;
    const double score = static_cast<double>(k) * (n - k) * (after - before) * (after - before);
    if (score > best_score) {
      best_score = score;
      split = k;
      level_before = before;
      level_after = after;
    }
  }
  if (split < 0) return std::nullopt;
  // The split of a noise-like sound falls where its power is high, after its first dips; its
  // start is where the power last rose above kEdgeLevel of the way from the level before to
  // the level after.
  constexpr double kEdgeLevel = 0.1;
  const double needed = level_before + kEdgeLevel * (level_after - level_before);
  long long edge = lo + split;
  while (edge > lo && p[edge - 1] >= needed) --edge;
  return begin_ + edge;
}

std::optional<double> BeamArrivalTimer::BeamLag(const Vec3& first, const Vec3& later, long long lo,
                                                long long hi) const {
  if (lo > hi) return std::nullopt;
  const auto beam = [&](const Vec3& u) {
    std::vector<double> b(static_cast<std::size_t>(length_), 0.0);
    for (const std::vector<double>& a : Aligned(u))
      for (long long i = 0; i < length_; ++i) b[i] += a[i];
    return b;
  };
  const std::vector<double> a = beam(first), b = beam(later);
  const auto R = [&](long long lag) {
    double sum = 0;
    for (long long t = std::max(0LL, -lag); t < length_ && t + lag < length_; ++t)
      sum += a[t] * b[t + lag];
    return sum;
  };
  long long best = lo;
  double best_r = R(lo);
  for (long long lag = lo + 1; lag <= hi; ++lag)
    if (const double r = R(lag); r > best_r) {
      best_r = r;
      best = lag;
    }
  if (!(best_r > 0)) return std::nullopt;
  // Quadratic through the best and its neighbours (when both lie in the range and it is a peak).
  if (best > lo && best < hi) {
    const double r0 = R(best - 1), r2 = R(best + 1), curvature = r0 - 2 * best_r + r2;
    if (curvature < 0) return best + 0.5 * (r0 - r2) / curvature;
  }
  return static_cast<double>(best);
}

}  // namespace diffloc
