// diffloc: named settings of the localizer (DESIGN §5.2, "Presets").
//
//   paper    the method as published: likelihood sum, convergence det (GV < σ_c), new
//            particles drawn uniformly, delays between arrivals ignored, an edge behind the
//            surface a ray hits refused (edge_reach_m 0, DESIGN §5.1), no particle within
//            0.5 m of the array (r_0)
//   diffloc  this project's defaults: likelihood product (ε = 0.2), convergence axis
//            (√λ_max < σ_axis), new particles drawn near the window's rays, delays used when
//            the observations carry them (DESIGN §5.5), an edge within 1 m of a ray's hit point
//            still diffracting (TracerOptions::edge_reach_m), none within 1 m of the array
//
// A preset sets only these keys (likelihood, epsilon, convergence, draw, delays,
// direction_spread, edge_reach_m, r_0); everything else keeps its value, and a key given beside a
// preset (in a parameter file or on the command line) overrides it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/localizer.h"

namespace diffloc {

enum class Preset { kDiffloc, kPaper };

// "diffloc" or "paper"; nullopt for anything else.
std::optional<Preset> ParsePreset(const std::string& name);
std::string PresetName(Preset preset);
// The names ParsePreset accepts, in the order the suite reports them.
const std::vector<std::string>& PresetNames();

// Sets the preset's keys (likelihood, epsilon, convergence, draw, delays, direction_spread,
// edge_reach_m, r_0) in *options.
void ApplyPreset(Preset preset, LocalizerOptions* options);

// The defaults with the preset applied.
LocalizerOptions PresetOptions(Preset preset);

}  // namespace diffloc
