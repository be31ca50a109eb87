// diffloc: GCC-PHAT time differences and the direction that fits them — the textbook localizer
// that SRP-PHAT is compared with (Knapp & Carter's generalised cross-correlation with the phase
// transform per microphone pair, then the plane-wave direction by weighted least squares on the
// pairs' delays). One direction per hop.
#pragma once

#include <vector>

#include "sim/array_signal.h"
#include "sim/mic_array.h"
#include "sim/srp_phat.h"

namespace diffloc {

// Per frame (SRP-PHAT's frame, window, band, PHAT-β and interpolation):
// 1. each pair (i, j) with baseline b_ij = (p_j − p_i)/c: τ_ij = the lag of the largest peak of its
//    PHAT cross-correlation R_ij within |τ| ≤ |b_ij| (the delays a plane wave can give),
//    refined by a parabola through the peak and its neighbours; w_ij = max(R_ij(τ_ij), 0);
// 2. u = argmin Σ w_ij (b_ij·u − τ_ij)² (weighted linear least squares), reported as û = u/|u|;
// 3. E = SRP-PHAT's E at û (the same normalised steered power, comparable with its peaks);
// 4. spread: the least-squares covariance s²(BᵀWB)⁻¹ (s² the weighted residual variance)
//    projected across û, over |u|, as a σ in degrees in [0.1, 90].
class GccPhat {
 public:
  // Uses `options`' frame, hop, tukey_alpha, band, phat_beta, interpolation and speed of sound.
  // Throws InputError for invalid options or array, or an array whose baselines do not span
  // three dimensions.
  GccPhat(const MicArray& array, double sample_rate_hz, const SrpPhatOptions& options);

  // The direction of the frame ending at sample (h + 1)·hop; none when no pair has a positive
  // peak.
  std::vector<ObservedDirection> Hop(const Channels& channels, long long h);
  std::vector<ObservedDirection> FrameEndingAt(const Channels& channels, long long end);

 private:
  SrpPhat srp_;  // the PHAT cross-correlations and E
  int hop_;
};

}  // namespace diffloc
