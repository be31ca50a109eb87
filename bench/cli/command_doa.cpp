// `diffloc doa --audio REC.wav (--array cube[:SIDE] | --mics mics.yaml) [--frontend KIND |
// --onset] [--out FILE]`: a front end that hears audio (sim/front_end.h) on a robot's own
// recording (DESIGN §6.4, §6.5) — by default SRP-PHAT hops as ODAS reports them; with --onset
// (kind onset) also each onset's arrivals with their delays — written as ODAS SSL JSON for
// `diffloc localize`.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "bench/cli/array_spec.h"
#include "bench/cli/command.h"
#include "bench/cli/doa_stream.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/string_format.h"
#include "core/text_file.h"
#include "scenarios/recording_front_end.h"
#include "scenarios/scenario.h"
#include "sim/array_recording.h"
#include "sim/front_end.h"
#include "sim/wav_source.h"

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
  // --stream: raw interleaved PCM from --audio (-, a growing file, tcp://HOST:PORT).
  bool stream = false;
  std::string format = "s16";
  std::optional<int> channels;
  double rate_hz = 16000;
  double idle_s = 0;
};

// srp-phat and gcc-phat hear each hop from its own frame: they can hear in blocks.
bool HearsHopByHop(const std::string& kind) { return kind == "srp-phat" || kind == "gcc-phat"; }

int RunDoaStream(const DoaArgs& args, const std::string& kind, const FrontEndContext& context,
                 CommandIo io) {
  if (!HearsHopByHop(kind))
    throw InputError("--stream: the " + kind +
                     " front end needs the whole recording (its noise floor); --stream hears "
                     "srp-phat and gcc-phat");
  if (!args.out.empty())
    throw InputError("--stream writes each hop to standard output as it is known: not with --out");
  if (args.rate_hz != context.sample_rate_hz)
    throw InputError("--rate " + ShortestNumber(args.rate_hz) +
                     ": --stream hears at the front end's rate, " +
                     ShortestNumber(context.sample_rate_hz) +
                     " Hz (resample the stream, or give a file to --audio without --stream)");
  const long long hops = HearRawStream(
      args.audio, args.format, args.channels.value_or(context.array.size()), args.idle_s, kind,
      context, [&](const std::string& text) { io.out << text << std::flush; }, io.err);
  io.err << "doa: " << hops << " hops of " << context.srp.hop << " samples from the stream\n";
  return 0;
}

// A file at the front end's rate, heard in blocks; the output written as it goes (atomically
// into --out).
int RunDoaInBlocks(const DoaArgs& args, const std::string& kind, const FrontEndContext& context,
                   CommandIo io) {
  long long hops = 0;
  if (args.out.empty()) {
    HearSoundFileInBlocks(
        args.audio, kind, context, [&](const std::string& t) { io.out << t; }, &hops);
  } else {
    WriteFileAtomically(args.out, [&](const std::filesystem::path& tmp) {
      std::ofstream file(tmp, std::ios::binary);
      HearSoundFileInBlocks(
          args.audio, kind, context, [&](const std::string& t) { file << t; }, &hops);
      if (!file.flush()) throw InputError(args.out + ": cannot write");
    });
  }
  io.err << StringPrintf("doa: %d channels, %.0f Hz, %lld hops of %d samples\n",
                         context.array.size(), context.sample_rate_hz, hops, context.srp.hop);
  return 0;
}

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
  if (args.stream) return RunDoaStream(args, front_end.kind, context, io);
  if (HearsHopByHop(front_end.kind) &&
      SoundFileReader(args.audio).sample_rate() == std::lround(context.sample_rate_hz))
    return RunDoaInBlocks(args, front_end.kind, context, io);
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

void AddDoaCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<DoaArgs>(sub, io, action, RunDoa);
  sub->add_option(
         "--audio", args->audio,
         "The array's recording: a sound file (one channel per mic), or with --stream raw PCM "
         "from - (standard input), a growing file or tcp://HOST:PORT")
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
  sub->add_flag("--stream", args->stream,
                "--audio is raw interleaved PCM (- for standard input, a file followed as it "
                "grows, or tcp://HOST:PORT): each hop's object is written to standard output as "
                "soon as it is known (srp-phat, gcc-phat)");
  sub->add_option("--format", args->format, "--stream's samples: s16, s32 or f32 (little-endian)")
      ->check(CLI::IsMember({"s16", "s32", "f32"}))
      ->capture_default_str();
  sub->add_option("--channels", args->channels,
                  "--stream's channels per frame (default: the array's microphones)");
  sub->add_option("--rate", args->rate_hz, "--stream's sample rate, Hz")->capture_default_str();
  sub->add_option("--idle-s", args->idle_s,
                  "--stream ends after this many seconds without a byte (0: at the end of "
                  "standard input, or on SIGINT/SIGTERM)")
      ->capture_default_str();
  sub->add_option("--out", args->out, "Write here (default: standard output)");
}

}  // namespace diffloc
