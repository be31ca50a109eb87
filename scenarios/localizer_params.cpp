#include "scenarios/localizer_params.h"
#include "core/string_format.h"
#include "core/text_file.h"

#include <fstream>
#include <functional>
#include <sstream>

#include "scenarios/yaml_reader.h"

namespace diffloc {
namespace {

using Reader =
    std::function<void(YamlMap&, const std::string&, LocalizerOptions*, OdasReadOptions*)>;
// The key's value as the YAML scalar a parameter file holds.
using Writer = std::function<std::string(const LocalizerOptions&, const OdasReadOptions&)>;

// How one key is read and written.
struct Access {
  Reader read;
  Writer write;
};

// A number or a flag, through `field`, which points into the options.
template <typename T>
Access Num(T* (*field)(LocalizerOptions*, OdasReadOptions*)) {
  Access a;
  a.read = [field](YamlMap& m, const std::string& key, LocalizerOptions* o, OdasReadOptions* d) {
    T* v = field(o, d);
    if constexpr (std::is_same_v<T, int>) {
      *v = m.Integer(key, *v);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      *v = m.Unsigned(key, *v);
    } else if constexpr (std::is_same_v<T, bool>) {
      *v = m.Boolean(key, *v);
    } else {
      *v = m.Number(key, *v);
    }
  };
  a.write = [field](const LocalizerOptions& o, const OdasReadOptions& d) {
    LocalizerOptions oc = o;
    OdasReadOptions dc = d;
    const T v = *field(&oc, &dc);
    if constexpr (std::is_same_v<T, bool>) {
      return std::string(v ? "true" : "false");
    } else if constexpr (std::is_same_v<T, double>) {
      return ShortestNumber(v);
    } else {
      return std::to_string(v);
    }
  };
  return a;
}

// A key whose value is one of a few names, each naming a value of the enum `field` of `group`.
template <typename Group, typename Enum>
Access Choice(Group LocalizerOptions::*group, Enum Group::*field,
              std::vector<std::pair<std::string, Enum>> names) {
  Access a;
  a.read = [=](YamlMap& m, const std::string& key, LocalizerOptions* o, OdasReadOptions*) {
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
  a.write = [=](const LocalizerOptions& o, const OdasReadOptions&) {
    for (const auto& [name, v] : names)
      if (v == (o.*group).*field) return name;
    return std::string("?");
  };
  return a;
}

#define DIFFLOC_FIELD(T, expr)                               \
  Num<T>([](LocalizerOptions* o, OdasReadOptions* d) -> T* { \
    (void)o;                                                 \
    (void)d;                                                 \
    return &(expr);                                          \
  })

struct LocalizerKey {
  std::string name;
  Access access;
  const char* meaning;  // one line, with its unit
};

// Every key of a parameter file, once: its name, how it is read and written, what it means.
const std::vector<LocalizerKey>& KeyTable() {
  static const std::vector<LocalizerKey> kKeys = {
      {"window_s", DIFFLOC_FIELD(double, o->window_s), "observations integrated per estimate, s"},
      {"hold_s", DIFFLOC_FIELD(double, o->hold_s),
       "a window without observations reports the last estimate up to this old, s (0: off)"},
      {"seed", DIFFLOC_FIELD(std::uint64_t, o->seed), "the particle filter's seed"},
      {"hop_s", DIFFLOC_FIELD(double, d->hop_s),
       "the ODAS hop the observations' timeStamp counts, s"},
      {"energy_threshold", DIFFLOC_FIELD(double, d->energy_threshold),
       "directions with a lower E are dropped"},
      {"onset_energy_threshold", DIFFLOC_FIELD(double, d->onset_energy_threshold),
       "onset arrivals (with delay_ms) with a lower E are dropped"},
      {"theta_merge_deg", DIFFLOC_FIELD(double, o->tracer.theta_merge_deg),
       "θ_merge: directions of a window closer than this form one arrival, degrees"},
      {"delay_merge_ms", DIFFLOC_FIELD(double, o->tracer.delay_merge_ms),
       "... unless both carry delays further apart than this, ms"},
      {"max_arrivals", DIFFLOC_FIELD(int, o->tracer.max_arrivals),
       "the strongest arrivals kept per window"},
      {"N_d", DIFFLOC_FIELD(int, o->tracer.N_d),
       "N_d: diffraction rays per diffraction (0: RA-SSL)"},
      {"v_th", DIFFLOC_FIELD(double, o->tracer.v_th),
       "v_th: a ray diffracts at an edge when v_d = cos θ_D reaches this"},
      {"edge_reach_m", DIFFLOC_FIELD(double, o->tracer.edge_reach_m),
       "an edge this far past the ray's hit point still diffracts it, m"},
      {"max_order", DIFFLOC_FIELD(int, o->tracer.max_order),
       "reflections + diffractions per traced path, at most"},
      {"max_diffractions", DIFFLOC_FIELD(int, o->tracer.max_diffractions),
       "diffractions per traced path, at most"},
      {"max_length_m", DIFFLOC_FIELD(double, o->tracer.max_length_m),
       "traced path length budget, m"},
      {"max_rays", DIFFLOC_FIELD(int, o->tracer.max_rays), "rays traced per window, at most"},
      {"theta_W_deg", DIFFLOC_FIELD(double, o->tracer.wedges.theta_W_deg),
       "θ_W: an edge is a wedge when its face normals differ by more, degrees"},
      {"min_wedge_length_m", DIFFLOC_FIELD(double, o->tracer.wedges.min_length_m),
       "merged wedges shorter than this are dropped, m"},
      {"wedge_merge_gap_m", DIFFLOC_FIELD(double, o->tracer.wedges.merge_gap_m),
       "collinear wedge pieces across a gap up to this join, m (0: off)"},
      {"wedge_merge_collinear_deg", DIFFLOC_FIELD(double, o->tracer.wedges.merge_collinear_deg),
       "... when their lines agree within this, degrees"},
      {"wedge_bevel_max_m", DIFFLOC_FIELD(double, o->tracer.wedges.bevel_max_m),
       "two parallel convex edges at most this apart are one bevelled edge, m"},
      {"wedge_min_face_depth_m", DIFFLOC_FIELD(double, o->tracer.wedges.min_face_depth_m),
       "a wedge whose shallower face is narrower than this is dropped, m"},
      {"wedge_face_normal_deg", DIFFLOC_FIELD(double, o->tracer.wedges.face_normal_deg),
       "a face's extent follows neighbours within this of its normal, degrees"},
      {"keller_cone", DIFFLOC_FIELD(bool, o->tracer.keller_cone),
       "diffraction rays on Keller's cone (false: the perpendicular-plane ablation)"},
      {"N_p", DIFFLOC_FIELD(int, o->filter.N_p), "N_p: particles"},
      {"sigma_m", DIFFLOC_FIELD(double, o->filter.sigma_m), "σ_m: motion noise per window, m"},
      {"sigma_w", DIFFLOC_FIELD(double, o->filter.sigma_w), "σ_w: a ray's width at the array, m"},
      {"sigma_theta_deg", DIFFLOC_FIELD(double, o->filter.sigma_theta_deg),
       "σ_θ: a direction's angular spread, degrees"},
      {"direction_spread",
       Choice(&LocalizerOptions::filter, &ParticleFilterOptions::direction_spread,
              {{"sigma_theta", DirectionSpread::kSigmaTheta},
               {"observed", DirectionSpread::kObserved},
               {"widened", DirectionSpread::kWidened}}),
       "each ray's spread: σ_θ, the front end's spread_deg, or the wider of both"},
      {"likelihood",
       Choice(&LocalizerOptions::filter, &ParticleFilterOptions::likelihood,
              {{"product", Likelihood::kProduct},
               {"sum", Likelihood::kSum},
               {"forward", Likelihood::kForward},
               {"hybrid", Likelihood::kHybrid}}),
       "the weight: product or sum of the trees' factors, forward scoring, or both"},
      {"epsilon", DIFFLOC_FIELD(double, o->filter.epsilon),
       "ε: the floor of each tree's factor under product"},
      {"forward_weight", DIFFLOC_FIELD(double, o->filter.forward_weight),
       "β: forward and hybrid add β times the forward log-likelihood (1: as DESIGN §5.6)"},
      {"convergence",
       Choice(&LocalizerOptions::filter, &ParticleFilterOptions::convergence,
              {{"axis", Convergence::kAxis}, {"det", Convergence::kDet}}),
       "when an estimate is reported: the cloud's largest axis, or det Σ"},
      {"draw",
       Choice(&LocalizerOptions::filter, &ParticleFilterOptions::draw,
              {{"rays", ParticleDraw::kRays}, {"uniform", ParticleDraw::kUniform}}),
       "new particles near the rays, or uniform in the room"},
      {"sigma_axis", DIFFLOC_FIELD(double, o->filter.sigma_axis),
       "axis: report when the cloud's largest standard deviation is below this, m"},
      {"sigma_c", DIFFLOC_FIELD(double, o->filter.sigma_c),
       "σ_c: det: report when det Σ is below this"},
      {"r_0", DIFFLOC_FIELD(double, o->filter.r_0), "no particle within this of the array, m"},
      {"recovery_fraction", DIFFLOC_FIELD(double, o->filter.recovery_fraction),
       "share of particles redrawn after each resampling"},
      {"box_margin", DIFFLOC_FIELD(double, o->filter.box_margin),
       "particles stay this far inside the mesh's bounds, m"},
      {"motion_tries", DIFFLOC_FIELD(int, o->filter.motion_tries),
       "a move into a solid or out of bounds is redrawn up to this often"},
      {"delays",
       Choice(&LocalizerOptions::filter, &ParticleFilterOptions::delays,
              {{"auto", DelayUse::kAuto}, {"off", DelayUse::kOff}}),
       "use the arrivals' delay_ms when they carry one (auto) or never (off)"},
      {"sigma_tau_ms", DIFFLOC_FIELD(double, o->filter.sigma_tau_ms),
       "σ_τ: the delay term's spread, ms"},
      {"epsilon_tau", DIFFLOC_FIELD(double, o->filter.epsilon_tau),
       "ε_τ: the floor of each arrival's delay factor"},
      {"speed_of_sound", DIFFLOC_FIELD(double, o->filter.speed_of_sound),
       "speed of sound for delays and forward scoring, m/s"},
      {"max_sources", DIFFLOC_FIELD(int, o->tracks.max_sources),
       "sources tracked at once, each its own filter (1: the paper's single filter)"},
      {"track_assign_support", DIFFLOC_FIELD(double, o->tracks.assign_support),
       "max_sources > 1: a ray-path tree joins the track whose particles' mean g_n is largest "
       "and at least this"},
      {"track_clear_ratio", DIFFLOC_FIELD(double, o->tracks.clear_ratio),
       "max_sources > 1: a track takes part in a window when track_present_trees of its trees "
       "have every other track's support below this times its own"},
      {"track_present_trees", DIFFLOC_FIELD(int, o->tracks.present_trees),
       "max_sources > 1: clearly own trees that make a track take part in a window"},
      {"track_birth_trees", DIFFLOC_FIELD(int, o->tracks.birth_trees),
       "max_sources > 1: trees no track explains that start a new track"},
      {"track_coactive_share", DIFFLOC_FIELD(double, o->tracks.coactive_share),
       "max_sources > 1: no birth while this share of the unexplained trees' hops also hold a "
       "present track's tree (above 1: off)"},
      {"track_coactive_support", DIFFLOC_FIELD(double, o->tracks.coactive_support),
       "max_sources > 1: a track's tree counts towards that share when its support is this"},
      {"track_forget_s", DIFFLOC_FIELD(double, o->tracks.forget_s),
       "max_sources > 1: a track without trees this long is forgotten, s"},
      {"track_merge_m", DIFFLOC_FIELD(double, o->tracks.merge_m),
       "max_sources > 1: two converged tracks closer than this become one, m"},
      {"forward_max_order", DIFFLOC_FIELD(int, o->forward.max_order),
       "forward scoring: reflections + diffractions per predicted path"},
      {"forward_max_reflections", DIFFLOC_FIELD(int, o->forward.max_reflections),
       "forward scoring: reflections per predicted path"},
      {"forward_max_diffractions", DIFFLOC_FIELD(int, o->forward.max_diffractions),
       "forward scoring: diffractions per predicted path"},
      {"forward_max_order_two_diffractions",
       DIFFLOC_FIELD(int, o->forward.max_order_two_diffractions),
       "forward scoring: with two diffractions, a predicted path's order at most"},
      {"forward_surface_tolerance_m", DIFFLOC_FIELD(double, o->forward.surface_tolerance_m),
       "forward scoring: reflectors fitted to the mesh within this, m"},
      {"forward_dynamic_range_db", DIFFLOC_FIELD(double, o->forward.dynamic_range_db),
       "forward scoring: arrivals this far below the strongest are not predicted, dB"},
      {"forward_hop_frame_ms", DIFFLOC_FIELD(double, o->forward.hop_frame_ms),
       "forward scoring: an ordinary hop's frame, ms"},
      {"forward_onset_frame_ms", DIFFLOC_FIELD(double, o->forward.onset_frame_ms),
       "forward scoring: an onset's short frame, ms"},
      {"forward_merge_db", DIFFLOC_FIELD(double, o->forward.merge_db),
       "forward scoring: arrivals within one frame and this level merge, dB"},
      {"forward_strong_db", DIFFLOC_FIELD(double, o->forward.strong_db),
       "forward scoring: predicted arrivals within this of the strongest must be heard, dB"},
      {"forward_heard_count", DIFFLOC_FIELD(int, o->forward.heard_count),
       "forward scoring: ... and among this many strongest"},
      {"forward_epsilon_miss", DIFFLOC_FIELD(double, o->forward.epsilon_miss),
       "forward scoring: ε_miss, the cost of a strong arrival not heard"},
      {"forward_delay_reference",
       Choice(&LocalizerOptions::forward, &ForwardOptions::reference_heard_first,
              std::vector<std::pair<std::string, bool>>{{"heard", true}, {"first", false}}),
       "forward scoring: delays count from the heard-first match or the first predicted"},

  };
  return kKeys;
}

#undef DIFFLOC_FIELD

}  // namespace

const std::vector<std::string>& LocalizerParamNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names{"preset"};
    for (const LocalizerKey& k : KeyTable()) names.push_back(k.name);
    return names;
  }();
  return kNames;
}

std::vector<LocalizerParamDoc> LocalizerParamDocs(const LocalizerOptions& options,
                                                  const OdasReadOptions& odas) {
  std::vector<LocalizerParamDoc> docs;
  for (const LocalizerKey& k : KeyTable())
    docs.push_back({k.name, k.access.write(options, odas), k.meaning});
  return docs;
}

std::string LocalizerParamsToYaml(const LocalizerOptions& options, const OdasReadOptions& odas) {
  std::string yaml =
      "# diffloc localizer parameters, resolved: every key with the value that ran (diffloc "
      "keys explains them)\n";
  for (const LocalizerParamDoc& d : LocalizerParamDocs(options, odas))
    yaml += d.name + ": " + d.value + "\n";
  return yaml;
}

Preset PresetFromName(const std::string& name, const std::string& what) {
  if (const auto preset = ParsePreset(name)) return *preset;
  std::string allowed;
  for (const std::string& p : PresetNames()) allowed += (allowed.empty() ? "" : ", ") + p;
  throw InputError(what + ": '" + name + "' is not a preset (one of " + allowed + ")");
}

namespace {

// The parameter file's mapping; an empty file is an empty mapping.
YAML::Node LoadParamsRoot(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file sets nothing
  if (!root.IsMap()) throw InputError(origin + ": expected a mapping of localizer keys");
  return root;
}

}  // namespace

void ApplyLocalizerKeys(const std::string& text, const std::string& origin, LocalizerOptions* o,
                        OdasReadOptions* odas) {
  const YAML::Node root = LoadParamsRoot(text, origin);
  YamlMap m(root, origin, "");
  for (const LocalizerKey& k : KeyTable()) k.access.read(m, k.name, o, odas);
  m.Finish();
}

void ParseLocalizerParams(const std::string& text, const std::string& origin, LocalizerOptions* o,
                          OdasReadOptions* odas, std::optional<Preset> preset_override) {
  const YAML::Node root = LoadParamsRoot(text, origin);
  YamlMap m(root, origin, "");
  const std::string file_preset = m.String("preset", "", PresetNames());
  if (preset_override) {
    ApplyPreset(*preset_override, o);
  } else if (!file_preset.empty()) {
    ApplyPreset(*ParsePreset(file_preset), o);
  }
  for (const LocalizerKey& k : KeyTable()) k.access.read(m, k.name, o, odas);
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
