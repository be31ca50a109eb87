#include "scenarios/scenario_keys.h"

namespace diffloc {

const KeyTable<ActivityOptions>& ActivityKeys() {
  using A = ActivityOptions;
  static const KeyTable<A> t = {
      {"clap_period_s", &A::clap_period_s}, {"clap_burst_s", &A::clap_burst_s},
      {"clap_jitter_s", &A::clap_jitter_s}, {"start_s", &A::start_s},
      {"talk_min_s", &A::talk_min_s},       {"talk_max_s", &A::talk_max_s},
      {"pause_min_s", &A::pause_min_s},     {"pause_max_s", &A::pause_max_s}};
  return t;
}

const KeyTable<ReconstructionOptions>& ReconstructionKeys() {
  using R = ReconstructionOptions;
  static const KeyTable<R> t = {{"grid_m", &R::grid_m},
                                {"jitter_m", &R::jitter_sigma_m},
                                {"holes", &R::holes},
                                {"hole_radius_m", &R::hole_radius_m}};
  return t;
}

const KeyTable<SimulationSpec>& SimulationKeys() {
  using S = SimulationSpec;
  static const KeyTable<S> t = {{"max_order", &S::max_order},
                                {"max_diffractions", &S::max_diffractions},
                                {"temperature_c", &S::temperature_c},
                                {"path_update_s", &S::path_update_s}};
  return t;
}

const KeyTable<FrontEndCommon>& SharedFrontEndKeys() {
  using C = FrontEndCommon;
  static const KeyTable<C> t = {{"hop_s", &C::hop_s},
                                {"max_directions", &C::max_directions},
                                {"noise_level_db", &C::noise_level_db}};
  return t;
}

const KeyTable<GeometricFrontEndOptions>& GeometricFrontEndKeys() {
  using G = GeometricFrontEndOptions;
  static const KeyTable<G> t = {{"snr_threshold_db", &G::snr_threshold_db},
                                {"array_aperture_m", &G::array_aperture_m},
                                {"spread_fraction", &G::spread_fraction},
                                {"max_spread_deg", &G::max_spread_deg},
                                {"max_frequency_hz", &G::max_frequency_hz},
                                {"level_fluctuation_db", &G::level_fluctuation_db},
                                {"max_suppression_deg", &G::max_suppression_deg},
                                {"spurious_rate", &G::spurious_rate},
                                {"spurious_max_energy", &G::spurious_max_energy},
                                {"delays", &G::delays},
                                {"delay_noise_ms", &G::delay_noise_ms}};
  return t;
}

const KeyTable<ImpulseResponseOptions>& AudioKeys() {
  using I = ImpulseResponseOptions;
  static const KeyTable<I> t = {{"sample_rate_hz", &I::sample_rate_hz},
                                {"filter_taps", &I::filter_taps},
                                {"diffuse_tail", &I::diffuse_tail},
                                {"max_ir_length_s", &I::max_length_s}};
  return t;
}

const KeyTable<SrpPhatOptions>& SrpKeys() {
  using P = SrpPhatOptions;
  static const KeyTable<P> t = {{"frame", &P::frame},
                                {"grid_level", &P::grid_level},
                                {"min_frequency_hz", &P::min_frequency_hz},
                                {"max_frequency_hz", &P::max_frequency_hz},
                                {"phat_beta", &P::phat_beta},
                                {"interpolation", &P::interpolation},
                                {"suppression_samples", &P::suppression_samples},
                                {"refine_radius_deg", &P::refine_radius_deg},
                                {"refine_step_deg", &P::refine_step_deg}};
  return t;
}

const KeyTable<OnsetOptions>& OnsetKeys() {
  using O = OnsetOptions;
  static const KeyTable<O> t = {{"energy_window_ms", &O::energy_window_ms},
                                {"energy_step_ms", &O::energy_step_ms},
                                {"rise_db", &O::rise_db},
                                {"history_ms", &O::history_ms},
                                {"floor_margin_db", &O::floor_margin_db},
                                {"min_gap_ms", &O::min_gap_ms},
                                {"backtrack_db", &O::backtrack_db},
                                {"backtrack_ms", &O::backtrack_ms},
                                {"frame", &O::frame},
                                {"step", &O::step},
                                {"before_ms", &O::before_ms},
                                {"after_ms", &O::after_ms},
                                {"tukey_alpha", &O::tukey_alpha},
                                {"min_frequency_hz", &O::min_frequency_hz},
                                {"max_frequency_hz", &O::max_frequency_hz},
                                {"phat_beta", &O::phat_beta},
                                {"threshold_factor", &O::threshold_factor},
                                {"noise_frames", &O::noise_frames},
                                {"rise_fraction", &O::rise_fraction},
                                {"beam_timing", &O::beam_timing},
                                {"edge_smooth_ms", &O::edge_smooth_ms},
                                {"max_arrivals", &O::max_arrivals},
                                {"theta_merge_deg", &O::theta_merge_deg}};
  return t;
}

}  // namespace diffloc
