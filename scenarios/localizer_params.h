// diffloc: localizer options from YAML (DESIGN §5.2: every default settable).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/localizer.h"
#include "core/odas_reader.h"
#include "scenarios/localizer_preset.h"

namespace diffloc {

// The keys a parameter file may hold: `preset` (paper | diffloc), then every key of the table in
// localizer_params.cpp, the one place they are named (`diffloc keys` lists them with their
// meanings and the presets' values).
const std::vector<std::string>& LocalizerParamNames();

// One key: its name, its value in the given options (as the YAML scalar a file holds), and one
// line of what it means, with its unit.
struct LocalizerParamDoc {
  std::string name, value, meaning;
};
std::vector<LocalizerParamDoc> LocalizerParamDocs(const LocalizerOptions& options,
                                                  const OdasReadOptions& odas);

// A parameter file with every key at its value in the options (no preset: it stands alone);
// ParseLocalizerParams reads it back to the same options.
std::string LocalizerParamsToYaml(const LocalizerOptions& options, const OdasReadOptions& odas);

// Reads a parameter file's YAML text into *options and *odas: first the preset (`preset_override`
// when given, else the file's `preset:` key, else the options are left as they are), then every
// other key, which overrides the preset. Unknown keys and bad values throw InputError
// "ORIGIN:LINE: KEY: …"; the result is validated.
void ParseLocalizerParams(const std::string& text, const std::string& origin,
                          LocalizerOptions* options, OdasReadOptions* odas,
                          std::optional<Preset> preset_override = std::nullopt);

// Reads the keys the text holds into *options and *odas, and nothing else: no `preset:` key (it is
// refused as unknown) and no validation of the result. This is how a preset's file applies
// (scenarios/localizer_preset.h); a user's parameter file goes through ParseLocalizerParams.
void ApplyLocalizerKeys(const std::string& text, const std::string& origin,
                        LocalizerOptions* options, OdasReadOptions* odas);

// The same from a file.
void LoadLocalizerParams(const std::filesystem::path& path, LocalizerOptions* options,
                         OdasReadOptions* odas,
                         std::optional<Preset> preset_override = std::nullopt);

// A preset's name from the command line (`what` names the option); InputError naming the allowed
// values otherwise.
Preset PresetFromName(const std::string& name, const std::string& what);

}  // namespace diffloc
