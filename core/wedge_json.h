// diffloc: wedges.json (DESIGN §8).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/wedge.h"

namespace diffloc {

// {"theta_W_deg": θ_W, "count": N, "wedges": [{"a": [x,y,z], "b": [...], "e_z", "n1", "n2", "t1",
//  "t2", "length_m", "theta_w_deg", "n", "pieces"}, …]}. Angles in degrees, as in every file.
nlohmann::json WedgesToJson(const std::vector<Wedge>& wedges, const WedgeOptions& options);

}  // namespace diffloc
