// diffloc: named settings of the localizer (docs/design.md §5.2, "Presets").
//
//   paper    the method as published (scenarios/presets/paper.yaml)
//   diffloc  this project's defaults (scenarios/presets/diffloc.yaml)
//
// A preset is a built-in parameter file, embedded at build time: it sets exactly the keys it
// holds (PresetKeys), everything else keeps its value, and a key given beside a preset (in a
// parameter file or on the command line) overrides it. The diffloc preset's values are the
// options' defaults.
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

// The preset's parameter file, as embedded from scenarios/presets/NAME.yaml.
const std::string& PresetFileText(Preset preset);

// The keys the preset's file sets, in file order.
std::vector<std::string> PresetKeys(Preset preset);

// Sets the preset's keys in *options and leaves every other field as it was.
void ApplyPreset(Preset preset, LocalizerOptions* options);

// The defaults with the preset applied.
LocalizerOptions PresetOptions(Preset preset);

}  // namespace diffloc
