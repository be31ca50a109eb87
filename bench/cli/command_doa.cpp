// `diffloc doa --audio REC.wav (--array cube[:SIDE] | --mics mics.yaml) [--frontend KIND |
// --onset] [--out FILE]`: a front end that hears audio (sim/front_end.h) on a robot's own
// recording (DESIGN §6.4, §6.5) — by default SRP-PHAT hops as ODAS reports them; with --onset
// (kind onset) also each onset's arrivals with their delays — written as ODAS SSL JSON for
// `diffloc localize`.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "bench/cli/array_spec.h"
#include "bench/cli/command.h"
#include "bench/eval/statistics.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/string_format.h"
#include "core/text_file.h"
#include "scenarios/recording_front_end.h"
#include "scenarios/scenario.h"
#include "sim/array_recording.h"
#include "sim/front_end.h"

namespace diffloc {
namespace {

std::vector<std::string> AudioKinds() {
  std::vector<std::string> kinds;
  for (const FrontEndType& t : FrontEndTypes())
    if (t.input == FrontEndInput::kAudio) kinds.push_back(t.name);
  return kinds;
}

struct DoaArgs {
  std::string audio, array, mics, out, settings;
  std::vector<std::string> overrides;                     // --set KEY=VALUE
  std::optional<std::string> frontend;                    // srp-phat unless --settings names a kind
  bool onset = false;                                     // --frontend onset
  double temperature_c = SimulationSpec{}.temperature_c;  // the scenarios' default
};

int RunDoa(const DoaArgs& args, CommandIo io) {
  if (args.onset && args.frontend && *args.frontend != "onset")
    throw InputError("doa: --onset is --frontend onset: not with --frontend " + *args.frontend);
  const std::optional<std::string> kind = args.onset ? "onset" : args.frontend;
  const RecordingFrontEnd front_end =
      ResolveRecordingFrontEnd(args.settings.empty() ? "" : ReadTextFile(args.settings),
                               args.settings, args.overrides, kind, args.temperature_c);
  FrontEndContext context = front_end.context;
  if (!front_end.array_given || !args.array.empty() || !args.mics.empty()) {
    if (front_end.array_given)
      throw InputError("doa: the settings name frontend.array: not with --array or --mics");
    context.array = ArrayFromCommandLine(args.array, args.mics);
  }
  const RecordedChannels rec =
      ReadArrayRecording(args.audio, context.array.size(), context.sample_rate_hz);
  std::string note;
  const Observations observed = HearRecording(front_end.kind, context, rec, &note);
  if (!note.empty()) io.err << "doa: " << note << "\n";
  const SrpPhatOptions& srp_options = context.srp;
  const bool onset = front_end.kind == "onset";
  std::size_t arrivals = 0;
  for (const Onset& o : observed.onsets) arrivals += o.arrivals.size();
  const std::size_t onsets = observed.onsets.size();
  const std::vector<OdasFrame>& hops = observed.hops;
  const std::string text = WriteOdasSsl(observed.Frames(), srp_options.max_directions);
  WriteOutput(io, args.out, text);
  std::string line =
      StringPrintf("doa: %zu channels, %.0f Hz%s, %zu hops of %d samples%s", rec.channels.size(),
                   rec.original_rate_hz,
                   rec.original_rate_hz != rec.sample_rate_hz
                       ? (" (resampled to " + ShortestNumber(rec.sample_rate_hz) + " Hz)").c_str()
                       : "",
                   hops.size(), srp_options.hop, onset ? "" : "\n");
  io.err << line;
  if (onset) io.err << ", " << onsets << " onsets with " << arrivals << " arrivals\n";
  return 0;
}

}  // namespace

void RegisterDoaCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<DoaArgs>();
  CLI::App* sub = app.add_subcommand(
      "doa", "Directions of arrival (ODAS SSL JSON) from a multichannel recording");
  sub->add_option("--audio", args->audio, "The array's recording (WAV, one channel per mic)")
      ->required();
  sub->add_option("--array", args->array,
                  "cube (side 0.3 m) or cube:SIDE (metres): 8 microphones at the corners, "
                  "channel i at (x, y, z) = (±SIDE/2) by bit 0, 1, 2 of i (- when 0), i.e. "
                  "channel 0 at (-,-,-), 1 (+,-,-), 2 (-,+,-), 3 (+,+,-), 4 (-,-,+) … 7 (+,+,+), "
                  "in the array frame of the poses");
  sub->add_option("--mics", args->mics, "YAML: microphones: [[x, y, z], ...] in channel order");
  sub->add_option(
         "--frontend", args->frontend,
         "The front end that hears the recording: " + FrontEndNames(FrontEndInput::kAudio) +
             " (default srp-phat, or the kind --settings names)")
      ->check(CLI::IsMember(AudioKinds()));
  sub->add_option("--settings", args->settings,
                  "YAML with a `frontend:` section as a scenario has it (kind, hop_s, "
                  "max_directions, array, srp: {min_frequency_hz, max_frequency_hz, grid_level, "
                  "phat_beta, frame, …}, onset: {…}; `diffloc keys` lists them): hear the "
                  "recording as a scenario's simulation was heard");
  sub->add_option("--set", args->overrides,
                  "KEY=VALUE, one front-end key over the settings (repeatable), e.g. --set "
                  "srp.min_frequency_hz=300 --set srp.max_frequency_hz=4000");
  sub->add_flag("--onset", args->onset,
                "--frontend onset: add each onset's arrivals with delay_ms: the first milliseconds "
                "after a clap or a "
                "syllable hold the sound round an obstacle's edge before the reflections bury it. "
                "Out of line of sight the localizer needs them: plain hops give one direction per "
                "window and no range");
  sub->add_option("--temperature-c", args->temperature_c,
                  "Air temperature (°C), for the speed of sound")
      ->capture_default_str()
      ->check(CLI::Range(-49.0, 59.0));
  sub->add_option("--out", args->out, "Write here (default: standard output)");
  sub->callback([=] { *action = [=] { return RunDoa(*args, io); }; });
}

}  // namespace diffloc
