// diffloc: localizer options from YAML (DESIGN §5.2: every default settable).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/localizer.h"
#include "core/localizer_preset.h"
#include "core/odas_reader.h"

namespace diffloc {

// The keys a parameter file may hold, besides `preset` (paper | diffloc): window_s, seed, hop_s,
// energy_threshold, theta_merge_deg, max_arrivals, N_d, v_th, max_order, max_diffractions,
// max_length_m, max_rays, theta_W_deg, min_wedge_length_m, wedge_merge_gap_m,
// wedge_merge_collinear_deg, wedge_bevel_max_m, wedge_min_face_depth_m, wedge_face_normal_deg,
// keller_cone (true; false is the ablation), N_p, sigma_m, sigma_w, sigma_theta_deg,
// direction_spread (sigma_theta | observed | widened), likelihood
// (product | sum), epsilon, convergence (axis | det), draw (rays | uniform), sigma_axis, sigma_c,
// r_0, recovery_fraction, box_margin, motion_tries.
const std::vector<std::string>& LocalizerParamNames();

// Reads a parameter file's YAML text into *options and *odas: first the preset (`preset_override`
// when given, else the file's `preset:` key, else the options are left as they are), then every
// other key, which overrides the preset. Unknown keys and bad values throw InputError
// "ORIGIN:LINE: KEY: …"; the result is validated.
void ParseLocalizerParams(const std::string& text, const std::string& origin,
                          LocalizerOptions* options, OdasReadOptions* odas,
                          std::optional<Preset> preset_override = std::nullopt);

// The same from a file.
void LoadLocalizerParams(const std::filesystem::path& path, LocalizerOptions* options,
                         OdasReadOptions* odas,
                         std::optional<Preset> preset_override = std::nullopt);

// A preset's name from the command line (`what` names the option); InputError naming the allowed
// values otherwise.
Preset PresetFromName(const std::string& name, const std::string& what);

}  // namespace diffloc
