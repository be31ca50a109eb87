#include "scenarios/scenario_keys.h"

#include "core/string_format.h"

namespace diffloc {

const KeyTable<ActivityOptions>& ActivityKeys() {
  using A = ActivityOptions;
  static const KeyTable<A> t = {
      {"clap_period_s", &A::clap_period_s, "seconds between clap bursts"},
      {"clap_burst_s", &A::clap_burst_s, "length of one clap burst, s"},
      {"clap_jitter_s", &A::clap_jitter_s,
       "each clap onset moves by a uniform draw within ± this, s"},
      {"start_s", &A::start_s, "when the first clap sounds, s"},
      {"talk_min_s", &A::talk_min_s, "shortest speech spurt, s"},
      {"talk_max_s", &A::talk_max_s, "longest speech spurt, s"},
      {"pause_min_s", &A::pause_min_s, "shortest pause between spurts, s"},
      {"pause_max_s", &A::pause_max_s, "longest pause between spurts, s"}};
  return t;
}

const KeyTable<ReconstructionOptions>& ReconstructionKeys() {
  using R = ReconstructionOptions;
  static const KeyTable<R> t = {
      {"grid_m", &R::grid_m, "every face re-tessellated to cells no larger than this, m"},
      {"jitter_m", &R::jitter_m, "σ of the isotropic Gaussian vertex noise, m"},
      {"holes", &R::holes, "small holes punched into the surfaces"},
      {"hole_radius_m", &R::hole_radius_m, "radius of each hole, m"}};
  return t;
}

const KeyTable<SimulationSpec>& SimulationKeys() {
  using S = SimulationSpec;
  static const KeyTable<S> t = {
      {"max_order", &S::max_order, "reflections + diffractions per path, at most"},
      {"max_diffractions", &S::max_diffractions, "diffractions per path, at most (0, 1 or 2)"},
      {"temperature_c", &S::temperature_c, "air temperature, °C (sets the speed of sound)"},
      {"path_update_s", &S::path_update_s,
       "paths are recomputed this often while anything moves, s"}};
  return t;
}

const KeyTable<FrontEndCommon>& SharedFrontEndKeys() {
  using C = FrontEndCommon;
  static const KeyTable<C> t = {
      {"hop_s", &C::hop_s, "time between observations (ODAS: 128 samples at 16 kHz), s"},
      {"max_directions", &C::max_directions, "directions reported per hop, at most"},
      {"noise_level_db", &C::noise_level_db,
       "background noise, dB SPL: the audibility floor and the sensor noise"}};
  return t;
}

const KeyTable<GeometricFrontEndOptions>& GeometricFrontEndKeys() {
  using G = GeometricFrontEndOptions;
  static const KeyTable<G> t = {
      {"snr_threshold_db", &G::snr_threshold_db,
       "a path is audible when it exceeds the noise by this much, dB"},
      {"array_aperture_m", &G::array_aperture_m,
       "the array size D in the direction error σ = spread_fraction·λ/D, m"},
      {"spread_fraction", &G::spread_fraction, "σ of a direction as a fraction of λ/D"},
      {"max_spread_deg", &G::max_spread_deg, "σ of a direction, at most, degrees"},
      {"max_frequency_hz", &G::max_frequency_hz,
       "bands above this do not count towards a direction's σ, Hz"},
      {"level_fluctuation_db", &G::level_fluctuation_db,
       "frame-to-frame fluctuation of a path's peak level, dB"},
      {"max_suppression_deg", &G::max_suppression_deg,
       "a path within half a main lobe of a stronger one is not reported; the half lobe at most, "
       "degrees"},
      {"spurious_rate", &G::spurious_rate, "probability per hop of a spurious noise direction"},
      {"spurious_max_energy", &G::spurious_max_energy,
       "a spurious direction's E is uniform in [0, this]"},
      {"delays", &G::delays,
       "the delay oracle: each reported path carries its delay (DESIGN §5.5)"},
      {"delay_noise_ms", &G::delay_noise_ms, "σ of the oracle's delay noise, ms"}};
  return t;
}

const KeyTable<ImpulseResponseOptions>& AudioKeys() {
  using I = ImpulseResponseOptions;
  static const KeyTable<I> t = {
      {"sample_rate_hz", &I::sample_rate_hz, "the array's sample rate, Hz"},
      {"filter_taps", &I::filter_taps, "taps of each path's linear-phase band filter"},
      {"diffuse_tail", &I::diffuse_tail,
       "add the exponentially decaying diffuse tail (Eyring T60)"},
      {"max_ir_length_s", &I::max_ir_length_s, "impulse responses stop here, s"}};
  return t;
}

const KeyTable<SrpPhatOptions>& SrpKeys() {
  using P = SrpPhatOptions;
  static const KeyTable<P> t = {
      {"frame", &P::frame, "samples per SRP-PHAT frame (ODAS: 512)"},
      {"grid_level", &P::grid_level, "icosahedral scan grid level (4: 2562 directions)"},
      {"min_frequency_hz", &P::min_frequency_hz, "PHAT band, lower edge, Hz"},
      {"max_frequency_hz", &P::max_frequency_hz, "PHAT band, upper edge, Hz"},
      {"phat_beta", &P::phat_beta,
       "PHAT-β: 1 is the phase transform, below keeps part of the magnitude"},
      {"interpolation", &P::interpolation,
       "cross-correlations evaluated this many times finer than the samples"},
      {"suppression_samples", &P::suppression_samples,
       "after a peak, each pair is zeroed within this many samples of its delay"},
      {"refine_radius_deg", &P::refine_radius_deg,
       "a peak is refined within this radius of its grid point, degrees"},
      {"refine_step_deg", &P::refine_step_deg, "the finest refinement step, degrees"}};
  return t;
}

const KeyTable<OnsetOptions>& OnsetKeys() {
  using O = OnsetOptions;
  static const KeyTable<O> t = {
      {"energy_window_ms", &O::energy_window_ms, "onset detection: energy window, ms"},
      {"energy_step_ms", &O::energy_step_ms, "onset detection: the energy every this, ms"},
      {"rise_db", &O::rise_db, "an onset is a rise of this much over the history's median, dB"},
      {"history_ms", &O::history_ms, "the history the rise is measured against, ms"},
      {"floor_margin_db", &O::floor_margin_db,
       "an onset lies this much above the recording's noise floor (its 10th percentile), dB"},
      {"min_gap_ms", &O::min_gap_ms, "onsets at least this far apart, ms"},
      {"octave_bands", &O::octave_bands,
       "also detect in each octave of the band: an onset where one rises and the whole band has "
       "none"},
      {"backtrack_db", &O::backtrack_db,
       "the onset moves back to where the energy first rose this much, dB"},
      {"backtrack_ms", &O::backtrack_ms, "at most this far back, ms"},
      {"frame", &O::frame, "short frame, samples (at least twice the array's largest delay)"},
      {"step", &O::step, "short frames every this many samples"},
      {"before_ms", &O::before_ms, "short frames from this long before the onset, ms"},
      {"after_ms", &O::after_ms, "to this long after it, ms"},
      {"tukey_alpha", &O::tukey_alpha, "the short frames' Tukey taper (1: Hann)"},
      {"min_frequency_hz", &O::min_frequency_hz, "the short frames' band, lower edge, Hz"},
      {"max_frequency_hz", &O::max_frequency_hz, "the short frames' band, upper edge, Hz"},
      {"phat_beta", &O::phat_beta, "the short frames' PHAT-β"},
      {"grid_level", &O::grid_level,
       "the short frames' scan grid level (0: frontend.srp.grid_level's)"},
      {"threshold_factor", &O::threshold_factor,
       "a peak counts at this many times the short frames' noise floor"},
      {"noise_frames", &O::noise_frames, "short frames of the quiet history that set that floor"},
      {"rise_fraction", &O::rise_fraction,
       "an arrival starts where the response towards it reaches this fraction of its peak"},
      {"beam_timing", &O::beam_timing,
       "time arrivals on the whitened beam's step (off: frame times)"},
      {"edge_smooth_ms", &O::edge_smooth_ms, "that beam's smoothing, ms"},
      {"beam_lag", &O::beam_lag,
       "later arrivals' delays from the lag between their beams and the first's"},
      {"persist_frames", &O::persist_frames,
       "a new peak counts when it is one in this many consecutive short frames"},
      {"max_arrivals", &O::max_arrivals, "arrivals per onset, at most"},
      {"theta_merge_deg", &O::theta_merge_deg,
       "a peak this close to an arrival already found is not new, degrees"}};
  return t;
}

namespace {

template <class T>
void AddDocs(const std::string& section, const KeyTable<T>& table, const T& defaults,
             std::vector<ScenarioKeyDoc>* out) {
  for (const KeyField<T>& f : table) {
    std::string value;
    std::visit(
        [&](auto member) {
          const auto v = defaults.*member;
          if constexpr (std::is_same_v<decltype(v), const bool>) {
            value = v ? "true" : "false";
          } else {
            value = ShortestNumber(v);
          }
        },
        f.member);
    out->push_back({section + "." + f.key, value, f.meaning});
  }
}

}  // namespace

std::vector<ScenarioKeyDoc> ScenarioKeyDocs() {
  const Scenario d;
  std::vector<ScenarioKeyDoc> docs;
  AddDocs("source.activity", ActivityKeys(), d.sources.front().activity, &docs);
  AddDocs("localizer_mesh", ReconstructionKeys(), d.localizer_mesh.reconstruction, &docs);
  AddDocs("simulation", SimulationKeys(), d.simulation, &docs);
  AddDocs("frontend", SharedFrontEndKeys(), d.frontend_common, &docs);
  AddDocs("frontend", GeometricFrontEndKeys(), d.geometric, &docs);
  AddDocs("frontend.audio", AudioKeys(), d.signal.audio, &docs);
  AddDocs("frontend.srp", SrpKeys(), d.signal.srp, &docs);
  AddDocs("frontend.onset", OnsetKeys(), d.signal.onset, &docs);
  return docs;
}

}  // namespace diffloc
