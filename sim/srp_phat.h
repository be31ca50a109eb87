// diffloc: SRP-PHAT directions of arrival, as ODAS computes them (DESIGN §6.4): what a real
// array's localizer reports, from the microphones' signals.
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/bands.h"
#include "sim/array_signal.h"
#include "sim/fft.h"
#include "sim/mic_array.h"
#include "sim/odas_writer.h"
#include "sim/sphere_grid.h"

namespace diffloc {

struct SrpPhatOptions {
  int frame = 512;  // samples per frame (32 ms at 16 kHz)
  // The frame's window: a Tukey window whose tapers take this fraction of it; 1 is the Hann
  // window (ODAS's), smaller keeps more of a short frame at full weight (DESIGN §6.5).
  double tukey_alpha = 1.0;
  int hop = 128;           // samples between frames (8 ms): one ODAS hop
  int max_directions = 4;  // ODAS reports up to 4 potential sources per hop
  int grid_level = 4;      // icosahedral scan grid: 2562 directions, about 4° apart
  // PHAT weighting over these frequencies (below, room modes and noise; above, nothing).
  double min_frequency_hz = 100.0;
  double max_frequency_hz = 8000.0;
  // PHAT-β: each pair's cross-spectrum is divided by |X_i X_j*|^β. 1 is the phase transform
  // (ODAS's). With β = 1 two coherent arrivals at the same instant from A and B give every pair
  // the phase of the mean of their delays, so the one peak lies between A and B; β < 1 keeps
  // part of the magnitude, and the sum of the two arrivals' terms peaks at A and at B. Each
  // pair is normalised so that one coherent plane wave still gives R_ij = 1 at its delay.
  double phat_beta = 1.0;
  // The cross-correlations are evaluated on a grid `interpolation` times finer than the
  // samples (zero-padded inverse FFT), then interpolated linearly.
  int interpolation = 4;
  // After a peak, each pair's cross-correlation is zeroed within this many samples of the
  // peak's delay (its main lobe), so the next peak is another sound, not the same one again.
  double suppression_samples = 2.0;
  // Each peak is refined around its grid point on a local grid of ±refine_radius_deg at
  // 4·refine_step_deg, then ±4·refine_step_deg at refine_step_deg around the best of those
  // (degrees). ODAS does less: it steps from its level-2 grid to its level-4 grid and reports
  // grid points, about 2° coarser than this.
  double refine_radius_deg = 4.0;
  double refine_step_deg = 0.5;
  double speed_of_sound = kDefaultSpeedOfSound;

  bool IsValid(std::string* error) const;
};

// The steered response power with phase transform on all microphone pairs:
// P(u) = Σ_{i<j} R_ij(τ_ij(u)), τ_ij(u) = (p_j − p_i)·u / c, with R_ij the inverse transform of
// X_i X_j* / |X_i X_j*|^β (β = 1: PHAT) normalised so that one coherent plane wave gives R_ij = 1
// at its delay.
// E = P / (number of pairs), clamped to [0, 1]. Directions are unit vectors in the array's
// frame, pointing to where the sound comes from.
class SrpPhat {
 public:
  // Throws InputError for invalid options or array.
  SrpPhat(const MicArray& array, double sample_rate_hz, const SrpPhatOptions& options);
  ~SrpPhat();

  // The directions of hop h, from the frame that ends at sample (h + 1)·hop (earlier samples
  // are zero), strongest first.
  std::vector<ObservedDirection> Hop(const Channels& channels, long long h);
  // The directions of the frame of `frame` samples ending at sample `end` (exclusive; samples
  // outside the signal are zero), strongest first, up to max_directions; the search ends after
  // the first whose E is below `stop_below` (that one is reported without its spread_deg, the
  // weaker ones are not sought: a caller that wants only the peaks above a threshold saves their
  // refinement).
  std::vector<ObservedDirection> FrameEndingAt(
      const Channels& channels, long long end,
      double stop_below = -std::numeric_limits<double>::infinity());
  // E of the same frame steered at each of `directions` (array frame, unit), no peak picking.
  std::vector<double> ResponsesAt(const Channels& channels, long long end,
                                  const std::vector<Vec3>& directions);
  // Every hop that fits in the signal: one frame per hop, time_stamp = h.
  std::vector<OdasFrame> Process(const Channels& channels);

  const SphereGrid& grid() const { return grid_; }

  // The PHAT cross-correlations themselves, for estimators built on them (sim/gcc_phat.h).
  // Correlate computes them for the frame ending at `end` (as FrameEndingAt does); then pair p
  // of pairs(), microphones (i, j), has R_p(ℓ) at lag ℓ in 1/interpolation samples, τ_ij(u) of
  // the class comment at ℓ = baseline(p)·u, and EnergyAt(u) the E of the pairs' sum (what
  // FrameEndingAt reports, which sums the pairs of each baseline first, to rounding). Only the lags
  // |ℓ| ≤ ⌈|baseline(p)|⌉ + 2 are computed (a unit direction reads |ℓ| ≤ |baseline(p)| + 1); the
  // others read 0.
  void Correlate(const Channels& channels, long long end);
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  const Vec3& baseline(std::size_t p) const { return baselines_[p]; }
  // R_p at any real lag ℓ: circular, linear between lags.
  double CorrelationAt(std::size_t p, double lag) const;
  double EnergyAt(const Vec3& u) const;

 private:
  // out[i] = P(u[i]) for i < n (each a double sum over the groups, in group order).
  void Responses(const Vec3* u, std::size_t n, double* out) const;
  // The spread of the peak at u of response `power` over the frame's `baseline` (the median of
  // the frame's first scan): the angle α at which the mean response on a ring of directions α
  // from u first falls to halfway between them (the half width at half maximum, bracketed by
  // rings at 2°, 4°, 8°, … 60°, the bracket halved to 1°, linear inside), as a Gaussian's
  // σ = HWHM / √(2 ln 2), degrees; 60° / √(2 ln 2) when no ring up to 60° falls that far.
  double PeakSpreadDeg(const Vec3& u, double power, double baseline) const;
  // The mean response on eight directions α (radians) from u, every 45° in the plane of the
  // unit vectors e1, e2 ⟂ u.
  double RingMean(const Vec3& u, const Vec3& e1, const Vec3& e2, double alpha) const;
  // A correlation linearly interpolated between lags `index` and `index + 1` (0 ≤ index < M).
  static float Lerp(const float* r, int index, float fraction) {
    return r[index] + fraction * (r[index + 1] - r[index]);
  }
  // The frame of `frame` samples ending at `end`, windowed, transformed: spectra_.
  void Spectra(const Channels& channels, long long end);
  // Pair p's cross-spectrum X_i X_j* / |X_i X_j*|^β over the bins kmin..kmax into `cross`, from
  // spectra_; returns the scale that makes one coherent plane wave's correlation peak at 1.
  double WeightedCrossSpectrum(std::size_t p, std::complex<double>* cross) const;
  // With PHAT (β = 1): adds pair p's C_k / |C_k| over the bins kmin..kmax to `sum`.
  void AddPhatCrossSpectrum(std::size_t p, std::complex<double>* sum) const;
  // The correlation of the bins kmin..kmax of `cross`, times `scale`, at the lags |ℓ| ≤ reach.
  void InverseInto(const std::complex<double>* cross, double scale, int reach, float* r);
  // Every group's correlation for the frame ending at `end`: what the scan reads.
  void CorrelateGroups(const Channels& channels, long long end);
  // P at every grid point, summed in float group by group as ScanAt does.
  void Scan(std::vector<double>* out) const;
  float ScanAt(std::size_t g) const;
  // The grid point Scan would put first (the lowest index among equals) after a suppression,
  // from `approximate`: P per grid point kept up to date by SuppressPeak within scan_slack_ of what
  // Scan gives; the points within 2·scan_slack_ of its maximum are summed again exactly.
  std::size_t ExactArgmax(const std::vector<double>& approximate);
  // Zeroes each group's main lobe around u's delay; when `approximate` is given, its grid points
  // that read a zeroed lag are updated by the change of their terms (not summed again).
  void SuppressPeak(const Vec3& u, std::vector<double>* approximate);
  // An index into a circular correlation of M lags.
  int Wrap(int lag) const { return mask_ >= 0 ? (lag & mask_) : ((lag % lags_) + lags_) % lags_; }

  MicArray array_;
  double fs_;
  SrpPhatOptions options_;
  SphereGrid grid_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<Vec3> baselines_;  // (p_j − p_i) fs·interpolation / c per pair: lag = b·u
  // The pairs grouped by baseline (identical vectors; in order of their first pair): P(u) sums
  // R_q(b_q·u) over groups q, R_q the sum of the group's pairs' correlations — the same sum as
  // over pairs, taken once per distinct baseline.
  std::vector<Vec3> group_baselines_;
  std::vector<std::vector<int>> group_pairs_;
  // Per [grid point][group] (Scan and ScanAt read one point's together): where in correlations_
  // the point reads the group's correlation (q·(M + 1) + the interpolated-sample index below its
  // delay, wrapped into the circular correlation) and the fraction towards the next lag.
  struct LagRead {
    int offset;
    float fraction;
  };
  std::vector<LagRead> reads_;
  std::vector<std::size_t> near_top_;  // ExactArgmax's candidates (scratch)
  // Per group, the grid points by the index they read (CSR over the M lags): the points reading
  // lags i and i + 1 are those of readers_[p][offsets_[p][i] .. offsets_[p][i + 1]).
  std::vector<std::vector<int>> reader_offsets_, readers_;
  std::vector<std::vector<float>> reader_fractions_;  // the fractions in readers_' order
  double scan_slack_ = 1e-3;  // how far an updated scan value may be from Scan's (constructor)
  int lags_ = 0;              // M
  int mask_ = -1;             // M − 1 when M is a power of two (Wrap is then a mask), else −1
  int kmin_ = 0, kmax_ = 0;
  double normalisation_ = 1;
  std::unique_ptr<RealFft> frame_fft_, lag_fft_;
  std::vector<double> window_, frame_;  // frame_: one microphone's windowed frame
  std::vector<std::vector<std::complex<double>>> spectra_;
  // With PHAT (β = 1), per microphone over the bins kmin..kmax: X / |X| and |X|².
  std::vector<std::vector<std::complex<double>>> units_;
  std::vector<std::vector<double>> powers_;
  std::vector<std::complex<double>> band_;  // one pair's weighted cross-spectrum, bins kmin..kmax
  std::vector<std::complex<double>> group_band_;  // a group's sum of them
  std::vector<int> reach_lags_;  // per pair: the lags kept, |ℓ| ≤ ⌈|b_p|⌉ + 2
  // Group q's correlation at q·(M + 1) + interpolated lag (circular), with r[0] repeated at M so
  // that r[i + 1] exists; pair_correlations_ the same, one vector per pair (Correlate's, for
  // CorrelationAt and EnergyAt).
  std::vector<float> correlations_;
  std::vector<std::vector<float>> pair_correlations_;
};

}  // namespace diffloc
