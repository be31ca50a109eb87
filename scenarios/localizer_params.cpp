#include "scenarios/localizer_params.h"
#include "core/text_file.h"

#include <fstream>
#include <functional>
#include <sstream>

#include "scenarios/yaml_reader.h"

namespace diffloc {
namespace {

using Reader =
    std::function<void(YamlMap&, const std::string&, LocalizerOptions*, OdasReadOptions*)>;

// Member readers for the table below.
template <typename T>
Reader Num(T* (*field)(LocalizerOptions*, OdasReadOptions*)) {
  return [field](YamlMap& m, const std::string& key, LocalizerOptions* o, OdasReadOptions* d) {
    T* v = field(o, d);
    if constexpr (std::is_same_v<T, int>) {
      *v = m.Integer(key, *v);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      *v = m.Unsigned(key, *v);
    } else {
      *v = m.Number(key, *v);
    }
  };
}

// A key whose value is one of a few names, each naming a value of the enum `field` of `group`.
template <typename Group, typename Enum>
Reader Choice(Group LocalizerOptions::*group, Enum Group::*field,
              std::vector<std::pair<std::string, Enum>> names) {
  return [=](YamlMap& m, const std::string& key, LocalizerOptions* o, OdasReadOptions*) {
    Enum& value = (o->*group).*field;
    std::vector<std::string> allowed;
    std::string current;
    for (const auto& [name, v] : names) {
      allowed.push_back(name);
      if (v == value) current = name;
    }
    const std::string chosen = m.String(key, current, allowed);
    for (const auto& [name, v] : names)
      if (name == chosen) value = v;
  };
}

#define DIFFLOC_FIELD(T, expr)                               \
  Num<T>([](LocalizerOptions* o, OdasReadOptions* d) -> T* { \
    (void)o;                                                 \
    (void)d;                                                 \
    return &(expr);                                          \
  })

// Every key of a parameter file, once: its name and how it is read.
const std::vector<std::pair<std::string, Reader>>& KeyTable() {
  static const std::vector<std::pair<std::string, Reader>> kKeys = {
      {"window_s", DIFFLOC_FIELD(double, o->window_s)},
      {"seed", DIFFLOC_FIELD(std::uint64_t, o->seed)},
      {"hop_s", DIFFLOC_FIELD(double, d->hop_s)},
      {"energy_threshold", DIFFLOC_FIELD(double, d->energy_threshold)},
      {"onset_energy_threshold", DIFFLOC_FIELD(double, d->onset_energy_threshold)},
      {"theta_merge_deg", DIFFLOC_FIELD(double, o->tracer.theta_merge_deg)},
      {"delay_merge_ms", DIFFLOC_FIELD(double, o->tracer.delay_merge_ms)},
      {"max_arrivals", DIFFLOC_FIELD(int, o->tracer.max_arrivals)},
      {"N_d", DIFFLOC_FIELD(int, o->tracer.N_d)},
      {"v_th", DIFFLOC_FIELD(double, o->tracer.v_th)},
      {"edge_reach_m", DIFFLOC_FIELD(double, o->tracer.edge_reach_m)},
      {"max_order", DIFFLOC_FIELD(int, o->tracer.max_order)},
      {"max_diffractions", DIFFLOC_FIELD(int, o->tracer.max_diffractions)},
      {"max_length_m", DIFFLOC_FIELD(double, o->tracer.max_length_m)},
      {"max_rays", DIFFLOC_FIELD(int, o->tracer.max_rays)},
      {"theta_W_deg", DIFFLOC_FIELD(double, o->tracer.wedges.theta_W_deg)},
      {"min_wedge_length_m", DIFFLOC_FIELD(double, o->tracer.wedges.min_length_m)},
      {"wedge_merge_gap_m", DIFFLOC_FIELD(double, o->tracer.wedges.merge_gap_m)},
      {"wedge_merge_collinear_deg", DIFFLOC_FIELD(double, o->tracer.wedges.merge_collinear_deg)},
      {"wedge_bevel_max_m", DIFFLOC_FIELD(double, o->tracer.wedges.bevel_max_m)},
      {"wedge_min_face_depth_m", DIFFLOC_FIELD(double, o->tracer.wedges.min_face_depth_m)},
      {"wedge_face_normal_deg", DIFFLOC_FIELD(double, o->tracer.wedges.face_normal_deg)},
      {"keller_cone",
       [](YamlMap& m, const std::string& key, LocalizerOptions* o, OdasReadOptions*) {
         o->tracer.keller_cone = m.Boolean(key, o->tracer.keller_cone);
       }},
      {"N_p", DIFFLOC_FIELD(int, o->filter.N_p)},
      {"sigma_m", DIFFLOC_FIELD(double, o->filter.sigma_m)},
      {"sigma_w", DIFFLOC_FIELD(double, o->filter.sigma_w)},
      {"sigma_theta_deg", DIFFLOC_FIELD(double, o->filter.sigma_theta_deg)},
      {"direction_spread",
       Choice(&LocalizerOptions::filter, &ParticleFilterOptions::direction_spread,
              {{"sigma_theta", DirectionSpread::kSigmaTheta},
               {"observed", DirectionSpread::kObserved},
               {"widened", DirectionSpread::kWidened}})},
      {"likelihood", Choice(&LocalizerOptions::filter, &ParticleFilterOptions::likelihood,
                            {{"product", Likelihood::kProduct},
                             {"sum", Likelihood::kSum},
                             {"forward", Likelihood::kForward},
                             {"hybrid", Likelihood::kHybrid}})},
      {"epsilon", DIFFLOC_FIELD(double, o->filter.epsilon)},
      {"convergence", Choice(&LocalizerOptions::filter, &ParticleFilterOptions::convergence,
                             {{"axis", Convergence::kAxis}, {"det", Convergence::kDet}})},
      {"draw", Choice(&LocalizerOptions::filter, &ParticleFilterOptions::draw,
                      {{"rays", ParticleDraw::kRays}, {"uniform", ParticleDraw::kUniform}})},
      {"sigma_axis", DIFFLOC_FIELD(double, o->filter.sigma_axis)},
      {"sigma_c", DIFFLOC_FIELD(double, o->filter.sigma_c)},
      {"r_0", DIFFLOC_FIELD(double, o->filter.r_0)},
      {"recovery_fraction", DIFFLOC_FIELD(double, o->filter.recovery_fraction)},
      {"box_margin", DIFFLOC_FIELD(double, o->filter.box_margin)},
      {"motion_tries", DIFFLOC_FIELD(int, o->filter.motion_tries)},
      {"delays", Choice(&LocalizerOptions::filter, &ParticleFilterOptions::delays,
                        {{"auto", DelayUse::kAuto}, {"off", DelayUse::kOff}})},
      {"sigma_tau_ms", DIFFLOC_FIELD(double, o->filter.sigma_tau_ms)},
      {"epsilon_tau", DIFFLOC_FIELD(double, o->filter.epsilon_tau)},
      {"speed_of_sound", DIFFLOC_FIELD(double, o->filter.speed_of_sound)},
      {"forward_max_order", DIFFLOC_FIELD(int, o->forward.max_order)},
      {"forward_max_reflections", DIFFLOC_FIELD(int, o->forward.max_reflections)},
      {"forward_max_diffractions", DIFFLOC_FIELD(int, o->forward.max_diffractions)},
      {"forward_surface_tolerance_m", DIFFLOC_FIELD(double, o->forward.surface_tolerance_m)},
      {"forward_dynamic_range_db", DIFFLOC_FIELD(double, o->forward.dynamic_range_db)},
      {"forward_hop_frame_ms", DIFFLOC_FIELD(double, o->forward.hop_frame_ms)},
      {"forward_onset_frame_ms", DIFFLOC_FIELD(double, o->forward.onset_frame_ms)},
      {"forward_merge_db", DIFFLOC_FIELD(double, o->forward.merge_db)},
      {"forward_strong_db", DIFFLOC_FIELD(double, o->forward.strong_db)},
      {"forward_heard_count", DIFFLOC_FIELD(int, o->forward.heard_count)},
      {"forward_epsilon_miss", DIFFLOC_FIELD(double, o->forward.epsilon_miss)},
      {"forward_delay_reference",
       Choice(&LocalizerOptions::forward, &ForwardOptions::reference_heard_first,
              std::vector<std::pair<std::string, bool>>{{"heard", true}, {"first", false}})},
  };
  return kKeys;
}

#undef DIFFLOC_FIELD

}  // namespace

const std::vector<std::string>& LocalizerParamNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names{"preset"};
    for (const auto& [name, reader] : KeyTable()) names.push_back(name);
    return names;
  }();
  return kNames;
}

Preset PresetFromName(const std::string& name, const std::string& what) {
  if (const auto preset = ParsePreset(name)) return *preset;
  std::string allowed;
  for (const std::string& p : PresetNames()) allowed += (allowed.empty() ? "" : ", ") + p;
  throw InputError(what + ": '" + name + "' is not a preset (one of " + allowed + ")");
}

void ParseLocalizerParams(const std::string& text, const std::string& origin, LocalizerOptions* o,
                          OdasReadOptions* odas, std::optional<Preset> preset_override) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file sets nothing
  if (!root.IsMap()) throw InputError(origin + ": expected a mapping of localizer keys");
  YamlMap m(root, origin, "");
  const std::string file_preset = m.String("preset", "", PresetNames());
  if (preset_override) {
    ApplyPreset(*preset_override, o);
  } else if (!file_preset.empty()) {
    ApplyPreset(*ParsePreset(file_preset), o);
  }
  for (const auto& [name, read] : KeyTable()) read(m, name, o, odas);
  m.Finish();
  std::string why;
  if (!o->IsValid(&why)) throw InputError(origin + ": " + why);
  if (!odas->IsValid(&why)) throw InputError(origin + ": " + why);
}

void LoadLocalizerParams(const std::filesystem::path& path, LocalizerOptions* o,
                         OdasReadOptions* odas, std::optional<Preset> preset_override) {
  ParseLocalizerParams(ReadTextFile(path), path.string(), o, odas, preset_override);
}

}  // namespace diffloc
