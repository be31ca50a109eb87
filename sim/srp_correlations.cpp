// diffloc: SRP-PHAT's cross-correlations (DESIGN §6.4): each frame's spectra, each pair's
// PHAT-β-weighted cross-spectrum, and its inverse at the lags a direction can read, per pair (for
// GCC-PHAT) or summed over the pairs of one baseline (for the steered response).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "sim/srp_phat.h"

namespace diffloc {

double SrpPhat::CorrelationAt(std::size_t p, double lag) const {
  const double floor = std::floor(lag);
  return Lerp(pair_correlations_[p].data(), Wrap(static_cast<int>(floor)),
              static_cast<float>(lag - floor));
}

double SrpPhat::EnergyAt(const Vec3& u) const {
  double sum = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) sum += CorrelationAt(p, baselines_[p].dot(u));
  return std::clamp(sum / static_cast<double>(pairs_.size()), 0.0, 1.0);
}

void SrpPhat::Spectra(const Channels& channels, long long end) {
  const int N = options_.frame;
  if (static_cast<int>(channels.size()) != array_.size())
    throw InputError("srp-phat: " + std::to_string(channels.size()) + " channels for " +
                     std::to_string(array_.size()) + " microphones");
  frame_.assign(N, 0.0);
  for (int m = 0; m < array_.size(); ++m) {
    const std::vector<double>& x = channels[m];
    // Samples outside the signal are 0: the frame's n from `first` to `last` (exclusive) hold it.
    const long long start = end - N, size = static_cast<long long>(x.size());
    const int first = static_cast<int>(std::clamp(-start, 0LL, static_cast<long long>(N)));
    const int last = static_cast<int>(
        std::clamp(size - start, static_cast<long long>(first), static_cast<long long>(N)));
    for (int n = first; n < last; ++n) frame_[n] = x[start + n] * window_[n];
    frame_fft_->Forward(frame_, &spectra_[m]);
    if (options_.phat_beta != 1.0) continue;
    // PHAT divides X_i X_j* by |X_i| |X_j|: each microphone's bins are divided by their own
    // magnitude once here (|X|² kept for the pairs' test), not each pair's product.
    const double* X = reinterpret_cast<const double*>(spectra_[m].data() + kmin_);
    double* unit = reinterpret_cast<double*>(units_[m].data());
    double* power = powers_[m].data();
    for (int k = 0; k <= kmax_ - kmin_; ++k) {
      const double re = X[2 * k], im = X[2 * k + 1];
      power[k] = re * re + im * im;
      const double magnitude = std::sqrt(std::max(power[k], 1e-300));
      unit[2 * k] = re / magnitude;
      unit[2 * k + 1] = im / magnitude;
    }
  }
}

void SrpPhat::AddPhatCrossSpectrum(std::size_t p, std::complex<double>* sum) const {
  // C_k / |C_k| = (X_i / |X_i|)(X_j / |X_j|)*, 0 where |C_k|² = |X_i|² |X_j|² ≤ 1e-60. Written
  // without branches, on the bins' doubles, so that the compiler takes two at once.
  const double* x = reinterpret_cast<const double*>(units_[pairs_[p].first].data());
  const double* y = reinterpret_cast<const double*>(units_[pairs_[p].second].data());
  const double* power_i = powers_[pairs_[p].first].data();
  const double* power_j = powers_[pairs_[p].second].data();
  double* out = reinterpret_cast<double*>(sum);
  for (int k = 0; k <= kmax_ - kmin_; ++k) {
    const double a = x[2 * k], b = x[2 * k + 1], c = y[2 * k], d = y[2 * k + 1];
    const double kept = power_i[k] * power_j[k] > 1e-60 ? 1.0 : 0.0;
    out[2 * k] += kept * (a * c + b * d);
    out[2 * k + 1] += kept * (b * c - a * d);
  }
}

double SrpPhat::WeightedCrossSpectrum(std::size_t p, std::complex<double>* cross) const {
  const std::complex<double>* Xi = spectra_[pairs_[p].first].data() + kmin_;
  const std::complex<double>* Xj = spectra_[pairs_[p].second].data() + kmin_;
  const int K = kmax_ - kmin_ + 1;
  if (options_.phat_beta == 1.0) {
    std::fill(cross, cross + K, std::complex<double>(0, 0));
    AddPhatCrossSpectrum(p, cross);
    return normalisation_;
  }
  // Σ_k |C_k|^(1−β): the peak, times M / 2, of one coherent plane wave's correlation.
  double weight = 0;
  for (int k = 0; k < K; ++k) {
    const double a = Xi[k].real(), b = Xi[k].imag(), c = Xj[k].real(), d = Xj[k].imag();
    const double re = a * c + b * d, im = b * c - a * d;
    const double a2 = re * re + im * im;
    if (!(a2 > 1e-60)) {
      cross[k] = 0.0;
      continue;
    }
    const double kept = std::pow(a2, 0.5 * (1 - options_.phat_beta));  // |C_k|^(1−β)
    const double gain = kept / std::sqrt(a2);
    cross[k] = {re * gain, im * gain};
    weight += kept;
  }
  return weight > 0 ? lags_ / (2.0 * weight) : 0.0;
}

void SrpPhat::InverseInto(const std::complex<double>* cross, double scale, int reach, float* r) {
  // Only the lags a direction can read (|ℓ| ≤ reach) are converted; the others stay 0.
  const int M = lags_;
  const bool all = 2 * reach + 1 >= M;
  lag_fft_->InverseBand(cross, kmin_, kmax_, scale, all ? M : reach + 1, all ? 0 : reach, r);
  r[M] = r[0];
}

void SrpPhat::Correlate(const Channels& channels, long long end) {
  Spectra(channels, end);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const double scale = WeightedCrossSpectrum(p, band_.data());
    InverseInto(band_.data(), scale, reach_lags_[p], pair_correlations_[p].data());
  }
}

void SrpPhat::CorrelateGroups(const Channels& channels, long long end) {
  Spectra(channels, end);
  const std::size_t K = band_.size();
  for (std::size_t q = 0; q < group_pairs_.size(); ++q) {
    const std::vector<int>& members = group_pairs_[q];
    const int reach = reach_lags_[members.front()];
    // The inverse transform is linear: the group's correlation is that of its pairs' scaled
    // cross-spectra summed (with PHAT every pair's scale is the same: applied once).
    std::fill(group_band_.begin(), group_band_.end(), std::complex<double>(0, 0));
    if (options_.phat_beta == 1.0) {
      for (int p : members) AddPhatCrossSpectrum(p, group_band_.data());
      InverseInto(group_band_.data(), normalisation_, reach, &correlations_[q * (lags_ + 1)]);
      continue;
    }
    for (int p : members) {
      const double scale = WeightedCrossSpectrum(p, band_.data());
      for (std::size_t k = 0; k < K; ++k) group_band_[k] += scale * band_[k];
    }
    InverseInto(group_band_.data(), 1.0, reach, &correlations_[q * (lags_ + 1)]);
  }
}

}  // namespace diffloc
