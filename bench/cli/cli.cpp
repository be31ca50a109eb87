#include "bench/cli/cli.h"

#include "bench/cli/command.h"
#include "bench/eval/parallel.h"
#include "core/error.h"

namespace diffloc {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"diffloc: diffraction-aware localization of a sound source out of line of sight"};
  app.name("diffloc");
  app.require_subcommand(1);
  CommandIo io{out, err};
  CommandAction action;
  RegisterWedgesCommand(app, io, &action);
  RegisterMeshInfoCommand(app, io, &action);
  RegisterSimulateCommand(app, io, &action);
  RegisterPathsCommand(app, io, &action);
  RegisterLocalizeCommand(app, io, &action);
  RegisterScoreCommand(app, io, &action);
  RegisterBenchCommand(app, io, &action);
  RegisterRunCommand(app, io, &action);
  RegisterSweepCommand(app, io, &action);
  RegisterDoaCommand(app, io, &action);
  RegisterOdasConfigCommand(app, io, &action);
  RegisterRenderCommand(app, io, &action);
  RegisterKeysCommand(app, io, &action);
  RegisterLiveCommand(app, io, &action);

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
