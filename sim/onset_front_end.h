// diffloc: the onset front end (DESIGN §6.5) — directions and delays of the first arrivals after
// each sound onset, from short frames, where the weak diffracted sound is heard before the
// strong reflections that follow it bury it in an ordinary 32 ms frame.
#pragma once

#include <string>
#include <vector>

#include "sim/array_signal.h"
#include "sim/beam_arrival_timer.h"
#include "sim/mic_array.h"
#include "sim/odas_writer.h"
#include "sim/srp_phat.h"

namespace diffloc {

struct OnsetOptions {
  // Onset detection on the mean over microphones of the energy in energy_window_ms, every
  // energy_step_ms: a rise of rise_db over the median of the preceding history_ms, at least
  // floor_margin_db above the recording's noise floor (its 10th percentile of that energy), at
  // least min_gap_ms after the previous onset.
  double energy_window_ms = 2.0;
  double energy_step_ms = 0.5;
  double rise_db = 10.0;
  double history_ms = 50.0;
  double floor_margin_db = 10.0;
  double min_gap_ms = 100.0;
  // true: the same detection in each octave of the short frames' band too (min_frequency_hz up,
  // a band-pass on every other microphone); an octave's onset counts where the whole band has none
  // within min_gap_ms: a syllable whose new harmonics rise while the others still hold the last
  // one's reverberation. false: the whole band's energy alone.
  bool octave_bands = true;
  // A detector set to rise_db fires on the strong sound, a few ms after a weak one that came
  // first; the onset is moved back to where the energy first rose backtrack_db over the
  // background, at most backtrack_ms before the detection.
  double backtrack_db = 3.0;
  double backtrack_ms = 10.0;
  // Short frames from before_ms before the onset to after_ms after it, every step samples.
  int frame = 64;  // 4 ms at 16 kHz: at least twice the array's largest inter-microphone delay
  int step = 16;   // 1 ms
  double before_ms = 1.0;
  double after_ms = 30.0;
  double tukey_alpha = 0.5;
  double min_frequency_hz = 300.0;
  double max_frequency_hz = 7000.0;
  // The short frames' PHAT-β (SrpPhatOptions::phat_beta): 1 is PHAT, as in the ordinary hops.
  double phat_beta = 1.0;
  // The short frames' scan grid (SrpPhatOptions::grid_level); 0, the default, is the ordinary
  // frames' (frontend.srp.grid_level). Each peak is then refined around its grid point as in the
  // ordinary hops (refine_radius_deg, refine_step_deg).
  int grid_level = 0;
  // A peak counts when its E is at least threshold_factor times the frames' noise floor: the
  // 90th percentile of the strongest E of noise_frames short frames spread over the quiet
  // history before the onset (short frames of diffuse sound have peaks of their own, well above
  // zero on the cube).
  double threshold_factor = 1.3;
  int noise_frames = 12;
  // An arrival's time: the earliest frame, going back from the one where it first peaked, from
  // which the response towards it stays at or above rise_fraction of that peak's E.
  double rise_fraction = 0.5;
  // Each arrival's time from the step of the whitened array's coherent power towards its
  // direction, smoothed over edge_smooth_ms (sim/beam_arrival_timer.h), searched from half a
  // frame before the frame where it was found to the end of the frame where it first peaked.
  // Off: the frame times above (biased by level: a strong sound peaks as soon as it enters a
  // frame).
  bool beam_timing = true;
  double edge_smooth_ms = 1.0;
  // With beam_timing: each later arrival's delay after the first from the lag of best match
  // between their beams (BeamArrivalTimer::BeamLag), searched from 4 ms before to 1 ms after its
  // edge's delay. Independent of how fast each sound rises (a voice's slow attack puts edges
  // 1–3 ms late), but in a room the beam towards a weak arrival holds the strong ones' leakage,
  // whose lags compete: off by default (docs/decisions/2026-12-18-onset-persistence.md).
  bool beam_lag = false;
  // A new peak counts only when the frames that start in the next persist_frames − 1 steps have a
  // peak within theta_merge_deg of it above the threshold too (1: the frame alone): a peak of the
  // noise in the first frames of a slowly rising sound is one frame's.
  int persist_frames = 1;
  int max_arrivals = 8;
  double theta_merge_deg = 10.0;  // a peak this close to an arrival already found is not new

  bool IsValid(std::string* error) const;
};

// One onset: where it is and what arrived after it.
struct Onset {
  long long sample = 0;                     // the onset (after backtracking)
  long long detected = 0;                   // where the rise_db detector fired
  double threshold = 0;                     // the E a peak needed
  double noise_floor = 0;                   // the short frames' noise floor before the onset
  std::vector<ObservedDirection> arrivals;  // in order of arrival, each with delay_ms
};

class OnsetFrontEnd {
 public:
  // `base` gives the interpolation, suppression, refinement and speed of sound; the frame,
  // window, band, peak count and (when set) grid come from `options`. Throws InputError for invalid
  // options, or a frame shorter than twice the array's largest delay.
  OnsetFrontEnd(const MicArray& array, double sample_rate_hz, const OnsetOptions& options,
                const SrpPhatOptions& base);

  // Onset samples in order (detection and backtracking only).
  std::vector<Onset> DetectOnsets(const Channels& channels) const;
  // Every onset with its arrivals.
  std::vector<Onset> Process(const Channels& channels);
  // As ODAS objects: one per onset with arrivals, at the hop holding the onset (hop in samples),
  // flagged OdasFrame::onset.
  static std::vector<OdasFrame> ToFrames(const std::vector<Onset>& onsets, int hop);

 private:
  // The onsets in one short-time energy series (sim/short_time_energy.h).
  std::vector<Onset> DetectIn(const std::vector<double>& energy) const;

  OnsetOptions options_;
  double fs_;
  SrpPhat srp_;
  BeamArrivalTimer timer_;
};

}  // namespace diffloc
