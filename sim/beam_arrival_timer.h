// diffloc: when each of an onset's arrivals began, from the leading edge of the array's coherent
// power steered at the arrival's direction, sample by sample (DESIGN §6.5, beyond it).
//
// The onset front end finds an arrival in the first short frame in which it is a peak. A strong
// sound is a peak as soon as its first millisecond is in the frame, a weak one only once it fills
// more of it, so frame times are biased by level: on static-clap-nlos-offplane-onset (seed 1) the
// ceiling reflection, 8 dB above the diffracted sound that precedes it by 4.5 ms, came out
// 2.1 ms early (median over the onsets). This timer measures every arrival the same way:
//   a_m(t) = w_m(t − p_m·u/c)                      (channel m aligned on direction u)
//   P_u(t) = Σ_{i<j} a_i(t) a_j(t) = ½[(Σ_m a_m)² − Σ_m a_m²]
// smoothed over smooth_ms. w are the channels whitened by one filter common to all of them,
// 1/√(mean_m |X_m(f)|²) averaged over 1 kHz, in the band and zero outside it, so that a pulse
// is sharp whatever its spectrum; the pairs' products keep only what is coherent from u. An
// arrival's time is the step of P_u in a search range around it (LeadingEdge): the same
// reference for a weak and a strong sound.
#pragma once

#include <complex>
#include <memory>
#include <optional>
#include <vector>

#include "sim/array_signal.h"
#include "sim/fft.h"
#include "sim/mic_array.h"

namespace diffloc {

class BeamArrivalTimer {
 public:
  // `smooth_ms` > 0; 0 ≤ min_frequency_hz < max_frequency_hz.
  BeamArrivalTimer(const MicArray& array, double sample_rate_hz, double min_frequency_hz,
                   double max_frequency_hz, double speed_of_sound, double smooth_ms);
  ~BeamArrivalTimer();

  // Whitens samples [begin, end) of every channel (zero outside the signal) and keeps their
  // spectra for Power and LeadingEdge. end > begin.
  void Load(const Channels& channels, long long begin, long long end);

  // P_u at every sample of the loaded segment (index 0 is sample `begin`), smoothed; `u` is a
  // unit vector in the array's frame towards where the sound comes from.
  std::vector<double> Power(const Vec3& u) const;

  // The leading edge of P_u within samples [from, to) (absolute, clamped to the segment). First
  // the step, by the two-level least-squares fit: the split that best divides the range into a
  // lower mean before and a higher mean after. A noise-like sound's power dips and spikes, so
  // that split falls where its power is high, after its first dips; the edge is the sample,
  // going back from the split, from which P_u stays at or above a tenth of the way from the
  // level before to the level after. nullopt when the range holds fewer than 8 samples or P_u
  // never rises in it.
  std::optional<long long> LeadingEdge(const Vec3& u, long long from, long long to) const;

  // How much later the sound from `later` arrived than the same sound from `first`: the lag ℓ in
  // [lo, hi] samples maximising Σ_t b_first(t) b_later(t + ℓ), b_u = Σ_m a_m the whitened beam
  // towards u, over the loaded segment; quadratic between the samples around the best. The
  // beams of one source's arrivals are copies of one waveform, so this does not depend on how
  // fast each rises (a voice's 15 ms attack puts LeadingEdge's step late, the more so the later
  // the sound stands out of the one before). nullopt when lo > hi or the beams do not correlate
  // positively there.
  std::optional<double> BeamLag(const Vec3& first, const Vec3& later, long long lo,
                                long long hi) const;

 private:
  MicArray array_;
  double fs_, min_hz_, max_hz_, c_;
  int smooth_ = 1;
  long long begin_ = 0, length_ = 0;
  std::unique_ptr<RealFft> fft_;
  std::vector<std::vector<std::complex<double>>> spectra_;  // whitened, per channel
  // The channels aligned on u (a_m of the class comment), each of length_ samples.
  std::vector<std::vector<double>> Aligned(const Vec3& u) const;
};

}  // namespace diffloc
