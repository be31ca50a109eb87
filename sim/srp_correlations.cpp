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
  return Lerp(pair_correlations_[p], Wrap(static_cast<int>(floor)),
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
  std::vector<double> frame(N);
  for (int m = 0; m < array_.size(); ++m) {
    const std::vector<double>& x = channels[m];
    for (int n = 0; n < N; ++n) {
      const long long i = end - N + n;
      frame[n] = (i >= 0 && i < static_cast<long long>(x.size())) ? x[i] * window_[n] : 0.0;
    }
    frame_fft_->Forward(frame, &spectra_[m]);
  }
}

double SrpPhat::WeightedCrossSpectrum(std::size_t p, std::complex<double>* cross) const {
  const std::complex<double>* Xi = spectra_[pairs_[p].first].data() + kmin_;
  const std::complex<double>* Xj = spectra_[pairs_[p].second].data() + kmin_;
  // Σ_k |C_k|^(1−β): the peak, times M / 2, of one coherent plane wave's correlation.
  double weight = 0;
  for (int k = 0; k <= kmax_ - kmin_; ++k) {
    // C_k = X_i X_j*, written out as std::complex's product computes it for finite values.
    const double a = Xi[k].real(), b = Xi[k].imag(), c = Xj[k].real(), d = Xj[k].imag();
    const double re = a * c + b * d, im = b * c - a * d;
    const double a2 = re * re + im * im;  // |C_k|²
    if (!(a2 > 1e-60)) {
      cross[k] = 0.0;
    } else if (options_.phat_beta == 1.0) {
      const double magnitude = std::sqrt(a2);
      cross[k] = {re / magnitude, im / magnitude};
    } else {
      const double kept = std::pow(a2, 0.5 * (1 - options_.phat_beta));  // |C_k|^(1−β)
      const double gain = kept / std::sqrt(a2);
      cross[k] = {re * gain, im * gain};
      weight += kept;
    }
  }
  const int M = lags_;
  return options_.phat_beta == 1.0 ? normalisation_ : weight > 0 ? M / (2.0 * weight) : 0.0;
}

void SrpPhat::InverseInto(const std::complex<double>* cross, double scale, int reach,
                          std::vector<float>* r) {
  // Only the lags a direction can read (|ℓ| ≤ reach) are converted; the others stay 0.
  const int M = lags_;
  const bool all = 2 * reach + 1 >= M;
  lag_fft_->InverseBand(cross, kmin_, kmax_, scale, all ? M : reach + 1, all ? 0 : reach,
                        r->data());
  (*r)[M] = (*r)[0];
}

void SrpPhat::Correlate(const Channels& channels, long long end) {
  Spectra(channels, end);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const double scale = WeightedCrossSpectrum(p, band_.data());
    InverseInto(band_.data(), scale, reach_lags_[p], &pair_correlations_[p]);
  }
}

void SrpPhat::CorrelateGroups(const Channels& channels, long long end) {
  Spectra(channels, end);
  const std::size_t K = band_.size();
  for (std::size_t q = 0; q < group_pairs_.size(); ++q) {
    const std::vector<int>& members = group_pairs_[q];
    const int reach = reach_lags_[members.front()];
    if (members.size() == 1) {  // one pair: its own correlation
      const double scale = WeightedCrossSpectrum(members.front(), band_.data());
      InverseInto(band_.data(), scale, reach, &correlations_[q]);
      continue;
    }
    // The inverse transform is linear: the group's correlation is that of its pairs' scaled
    // cross-spectra summed.
    std::fill(group_band_.begin(), group_band_.end(), std::complex<double>(0, 0));
    for (int p : members) {
      const double scale = WeightedCrossSpectrum(p, band_.data());
      for (std::size_t k = 0; k < K; ++k) group_band_[k] += scale * band_[k];
    }
    InverseInto(group_band_.data(), 1.0, reach, &correlations_[q]);
  }
}

}  // namespace diffloc
