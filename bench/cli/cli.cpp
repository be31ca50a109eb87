#include "bench/cli/cli.h"

#include "bench/cli/command.h"
#include "bench/eval/parallel.h"
#include "core/error.h"

namespace diffloc {
namespace {

// Every command, in the order `diffloc --help` lists them: its name, its one-line summary, and
// what adds its options and binds its action.
struct CommandEntry {
  const char* name;
  const char* about;
  void (*add)(CLI::App* sub, CommandIo io, CommandAction* action);
};

const CommandEntry kCommands[] = {
    {"wedges", "Extract the wedges (convex diffracting edges) of a mesh", AddWedgesCommand},
    {"mesh-info", "Describe a mesh: triangles, bounds, open edges, wedges", AddMeshInfoCommand},
    {"simulate", "Simulate a scenario: observations, poses, truth", AddSimulateCommand},
    {"paths", "Propagation paths between a source and a receiver", AddPathsCommand},
    {"localize", "Localize a source from a mesh, ODAS output and poses", AddLocalizeCommand},
    {"score", "Score estimates.csv against truth.csv", AddScoreCommand},
    {"bench", "Run the paper suite (every built-in scenario, both presets, over seeds)",
     AddBenchCommand},
    {"run", "One scenario end to end over seeds: simulate, localize, score", AddRunCommand},
    {"sweep", "A grid over localizer, front-end and scenario keys, over seeds (resumable)",
     AddSweepCommand},
    {"doa", "Directions of arrival (ODAS SSL JSON) from a multichannel recording", AddDoaCommand},
    {"odas-config", "An ODAS configuration for the array (SSL to JSON)", AddOdasConfigCommand},
    {"render",
     "Draw a figure offscreen as PNG (DESIGN 13): of a scenario's run, a results folder, or your "
     "own data (scene-top, scene-perspective: --mesh with any of --poses/--pose, --estimates, "
     "--truth; error-time: --estimates and --truth)",
     AddRenderCommand},
    {"keys", "Every scenario and localizer key with its default and meaning", AddKeysCommand},
    {"live", "Localize from a stream of ODAS SSL JSON, one JSON line per window as it closes",
     AddLiveCommand},
};

}  // namespace

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"diffloc: diffraction-aware localization of a sound source out of line of sight"};
  app.name("diffloc");
  app.require_subcommand(1);
  CommandIo io{out, err};
  CommandAction action;
  for (const CommandEntry& c : kCommands) c.add(app.add_subcommand(c.name, c.about), io, &action);

  // CLI11 reports a mistyped command only as "a subcommand is required"; name it instead.
  bool known = argc < 2 || argv[1][0] == '-';
  if (!known)
    for (const CLI::App* sub : app.get_subcommands({})) known |= sub->get_name() == argv[1];
  if (!known) {
    err << "diffloc: error: unknown command '" << argv[1]
        << "'\n(run 'diffloc --help' for the commands)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "diffloc: error: " << e.what() << "\n(run 'diffloc --help' for the usage)\n";
    return 2;
  }
  if (!action) {
    err << "diffloc: error: no command given\n";
    return 2;
  }
  try {
    return action();
  } catch (const InputError& e) {
    err << "diffloc: error: " << e.what() << "\n";
    return 2;
  } catch (const Interrupted&) {
    err << "diffloc: interrupted: the files written are whole; rerun to resume (a sweep goes on "
           "where it stopped)\n";
    return 130;
  } catch (const std::exception& e) {
    err << "diffloc: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    err << "diffloc: internal error: unknown exception\n";
    return 1;
  }
}

}  // namespace diffloc
