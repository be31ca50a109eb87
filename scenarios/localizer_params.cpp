#include "scenarios/localizer_params.h"

#include <fstream>
#include <sstream>

#include "scenarios/yaml_reader.h"

namespace diffloc {

void LoadLocalizerParams(const std::filesystem::path& path, LocalizerOptions* o,
                         OdasReadOptions* odas) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string() + ": no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(path.string() + ":" + std::to_string(e.mark.line + 1) +
                     ": not valid YAML: " + e.msg);
  }
  YamlMap m(root, path.string(), "");
  o->window_s = m.Number("window_s", o->window_s);
  o->seed = m.Unsigned("seed", o->seed);
  odas->hop_s = m.Number("hop_s", odas->hop_s);
  odas->energy_threshold = m.Number("energy_threshold", odas->energy_threshold);
  TracerOptions& t = o->tracer;
  t.theta_merge_deg = m.Number("theta_merge_deg", t.theta_merge_deg);
  t.max_arrivals = m.Integer("max_arrivals", t.max_arrivals);
  t.N_d = m.Integer("N_d", t.N_d);
  t.v_th = m.Number("v_th", t.v_th);
  t.max_order = m.Integer("max_order", t.max_order);
  t.max_diffractions = m.Integer("max_diffractions", t.max_diffractions);
  t.max_length_m = m.Number("max_length_m", t.max_length_m);
  t.wedges.theta_W_deg = m.Number("theta_W_deg", t.wedges.theta_W_deg);
  ParticleFilterOptions& f = o->filter;
  f.N_p = m.Integer("N_p", f.N_p);
  f.sigma_m = m.Number("sigma_m", f.sigma_m);
  f.sigma_w = m.Number("sigma_w", f.sigma_w);
  f.sigma_theta_deg = m.Number("sigma_theta_deg", f.sigma_theta_deg);
  f.sigma_c = m.Number("sigma_c", f.sigma_c);
  f.r_0 = m.Number("r_0", f.r_0);
  f.recovery_fraction = m.Number("recovery_fraction", f.recovery_fraction);
  f.box_margin = m.Number("box_margin", f.box_margin);
  m.Finish();
  std::string why;
  if (!o->IsValid(&why)) throw InputError(path.string() + ": " + why);
  if (!odas->IsValid(&why)) throw InputError(path.string() + ": " + why);
}

}  // namespace diffloc
