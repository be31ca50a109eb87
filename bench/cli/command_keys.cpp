// `diffloc keys [--resolved [--preset P] [--params FILE]]`: every key a scenario or a parameter
// file may hold, with its default and what it means, from the tables that read and write them;
// with --resolved, the parameter file that a localizer run with those options reads.
#include <algorithm>
#include <memory>

#include "bench/cli/command.h"
#include "scenarios/localizer_params.h"
#include "scenarios/localizer_preset.h"
#include "scenarios/scenario.h"
#include "sim/front_end.h"

namespace diffloc {
namespace {

struct KeysArgs {
  bool resolved = false;
  std::string preset = "diffloc", params;
};

// "key = value" padded to one column, then the meaning.
void PrintRow(std::ostream& out, const std::string& left, const std::string& meaning,
              std::size_t width) {
  out << "  " << left << std::string(width > left.size() ? width - left.size() : 1, ' ') << meaning
      << "\n";
}

int RunKeys(const KeysArgs& args, CommandIo io) {
  LocalizerOptions options;
  OdasReadOptions odas;
  ApplyPreset(PresetFromName(args.preset, "--preset"), &options);
  if (!args.params.empty()) LoadLocalizerParams(args.params, &options, &odas);
  if (args.resolved) {
    io.out << LocalizerParamsToYaml(options, odas);
    return 0;
  }
  const std::vector<ScenarioKeyDoc> scenario = ScenarioKeyDocs();
  std::size_t width = 0;
  for (const ScenarioKeyDoc& d : scenario)
    width = std::max(width, d.key.size() + d.value.size() + 5);
  io.out << "Scenario YAML (diffloc simulate FILE): plain keys, their defaults and meanings. "
            "Tracks, rooms, files and the array are in the resolved scenario.yaml that "
            "simulate writes.\n";
  io.out << "frontend.kind (default geometric):\n";
  for (const FrontEndType& t : FrontEndTypes())
    PrintRow(io.out, t.name,
             std::string(t.input == FrontEndInput::kAudio ? "[audio] " : "[paths] ") + t.summary,
             width);
  for (const ScenarioKeyDoc& d : scenario)
    PrintRow(io.out, d.key + " = " + d.value, d.meaning, width);

  LocalizerOptions paper;
  ApplyPreset(Preset::kPaper, &paper);
  const std::vector<LocalizerParamDoc> ours = LocalizerParamDocs(options, odas);
  const std::vector<LocalizerParamDoc> theirs = LocalizerParamDocs(paper, OdasReadOptions{});
  io.out << "\nLocalizer parameters (--params FILE; preset: paper | diffloc first, then each key "
            "overrides it): the value under --preset "
         << args.preset << (args.params.empty() ? "" : " and " + args.params)
         << " [the paper preset's]\n";
  width = 0;
  for (std::size_t i = 0; i < ours.size(); ++i)
    width =
        std::max(width, ours[i].name.size() + ours[i].value.size() + theirs[i].value.size() + 8);
  for (std::size_t i = 0; i < ours.size(); ++i)
    PrintRow(io.out, ours[i].name + " = " + ours[i].value + " [" + theirs[i].value + "]",
             ours[i].meaning, width);
  io.out << "\nPresets (built-in parameter files, scenarios/presets/NAME.yaml; each sets exactly "
            "these keys):\n";
  for (const std::string& name : PresetNames()) {
    std::string keys;
    for (const std::string& k : PresetKeys(*ParsePreset(name)))
      keys += (keys.empty() ? "" : ", ") + k;
    PrintRow(io.out, name, keys, width);
  }
  return 0;
}

}  // namespace

void AddKeysCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<KeysArgs>(sub, io, action, RunKeys);
  sub->add_flag("--resolved", args->resolved,
                "Print instead the parameter file (YAML, every key) of --preset and --params, "
                "which --params reads back");
  sub->add_option("--preset", args->preset, "paper | diffloc")->capture_default_str();
  sub->add_option("--params", args->params, "A parameter file over the preset");
}

}  // namespace diffloc
