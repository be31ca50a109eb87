// diffloc: localizer options from a YAML file (DESIGN §5.2: every default settable).
#pragma once

#include <filesystem>

#include "core/localizer.h"
#include "core/odas_reader.h"

namespace diffloc {

// Overrides the options named in the file; unknown keys and bad values throw InputError
// "FILE:LINE: KEY: …". Keys: window_s, seed, hop_s, energy_threshold, theta_merge_deg,
// max_arrivals, N_d, v_th, max_order, max_diffractions, max_length_m, theta_W_deg, N_p, sigma_m,
// sigma_w, sigma_theta_deg, sigma_c, r_0, recovery_fraction, box_margin.
void LoadLocalizerParams(const std::filesystem::path& path, LocalizerOptions* options,
                         OdasReadOptions* odas);

}  // namespace diffloc
