// diffloc: paths.json (DESIGN §8).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/propagation_paths.h"

namespace diffloc {

// {"bands_hz": [...], "source": [...], "receiver": [...], "paths": [{"kind", "order", "points",
//  "length_m", "delay_s", "arrival_dir", "gain_db", "gain_re", "gain_im"}, …]}.
nlohmann::json PathsToJson(const std::vector<PropagationPath>& paths, const Vec3& source,
                           const Vec3& receiver);

}  // namespace diffloc
