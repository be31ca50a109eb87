// `diffloc live --mesh M (--pose … | --poses P) --odas SRC`: the localizer on a stream of ODAS
// SSL JSON — standard input (`-`), a file followed as it grows, or `tcp://HOST:PORT`, where diffloc
// listens and odaslive connects as its SSL sink (`odas-config --ssl-socket HOST:PORT`). One JSON
// line per window, flushed as soon as the window closes:
//   {"t":…,"x":…,"y":…,"z":…,"converged":…,"axis_m":…,"ess":…}   (x, y, z null without an estimate)
// Faults are expected (DESIGN §9): a malformed, truncated or out-of-order object is skipped with a
// warning naming its byte offset (core/odas_stream.h); a connection that drops is waited for
// again; a hop outside the poses is skipped with a warning (its window gets no directions).
// SIGINT and SIGTERM end the stream: the open window is stepped and written, and live exits 0.

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/cli/byte_stream.h"
#include "bench/cli/command.h"
#include "bench/cli/localizer_inputs.h"
#include "core/error.h"
#include "core/odas_stream.h"

namespace diffloc {
namespace {

struct LiveArgs {
  LocalizerInputArgs inputs;
  std::string odas;
  double idle_s = 0;
};

int RunLive(const LiveArgs& args, CommandIo io) {
  if (!(args.idle_s >= 0)) throw InputError("--idle-s: must be >= 0");
  LocalizerInputs in = LoadLocalizerInputs(args.inputs, io.err);
  Localizer localizer(in.mesh, in.options);
  long long windows = 0, estimates = 0, hops_outside = 0;
  LocalizerStream stream(&localizer, &in.poses, [&](const WindowEstimate& e) {
    nlohmann::ordered_json line;
    line["t"] = std::round(e.t * 1e6) / 1e6;  // the window centre, without binary noise
    for (int i = 0; i < 3; ++i)
      line[std::string(1, "xyz"[i])] =
          e.converged ? nlohmann::ordered_json(e.position[i]) : nlohmann::ordered_json(nullptr);
    line["converged"] = e.converged;
    line["axis_m"] = e.axis_m;
    line["ess"] = e.ess;
    io.out << line.dump() << std::endl;  // flushed: the robot reads it now
    ++windows;
    estimates += e.converged;
  });
  const auto warn = [&](const std::string& w) { io.err << "diffloc live: " << w << std::endl; };
  OdasStreamParser parser(
      args.odas, in.odas,
      [&](const OdasHop& hop) {
        try {
          stream.Add(hop);
        } catch (const InputError& e) {
          ++hops_outside;
          warn(args.odas + ": timeStamp " + std::to_string(hop.time_stamp) + ": " + e.what() +
               "; skipped");
        }
      },
      warn);

  ReadByteStream("--odas", args.odas, args.idle_s,
                 {[&](std::string_view bytes) { parser.Feed(bytes); }, [&] { parser.End(); }},
                 io.err);
  parser.End();
  stream.Finish();
  io.err << "diffloc live: " << parser.bytes() << " bytes, " << parser.objects_used()
         << " objects used, " << parser.objects_skipped() << " skipped, " << hops_outside
         << " outside the poses; " << windows << " windows, " << estimates << " estimates\n";
  return 0;
}

}  // namespace

void RegisterLiveCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<LiveArgs>();
  CLI::App* sub = app.add_subcommand(
      "live", "Localize from a stream of ODAS SSL JSON, one JSON line per window as it closes");
  AddLocalizerInputOptions(sub, &args->inputs);
  sub->add_option("--odas", args->odas,
                  "The stream: - (standard input), a file (followed as it grows) or "
                  "tcp://HOST:PORT (listen; odaslive connects, see odas-config --ssl-socket)")
      ->required();
  sub->add_option("--idle-s", args->idle_s,
                  "End after this many seconds without a byte (0: only at the end of standard "
                  "input, or on SIGINT/SIGTERM)")
      ->capture_default_str();
  sub->callback([=] { *action = [=] { return RunLive(*args, io); }; });
}

}  // namespace diffloc
