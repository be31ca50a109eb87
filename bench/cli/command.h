// diffloc: how subcommands plug into the command line (internal to bench/).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>

#include "core/atomic_file.h"

namespace diffloc {

struct CommandIo {
  std::ostream& out;
  std::ostream& err;
};

// The action of the subcommand that was selected; returns the exit code. It may throw
// InputError (exit 2) or any other exception (exit 1).
using CommandAction = std::function<int()>;

// A command's main output: to standard output when `path` is empty, else written atomically to
// the file. True when a file was written (the caller then says so).
inline bool WriteOutput(CommandIo io, const std::string& path, const std::string& text) {
  if (path.empty()) {
    io.out << text;
    return false;
  }
  WriteFileAtomically(path, text);
  return true;
}

// Binds the subcommand `sub` to a fresh Args, which its options fill: once it is parsed, its
// action, run(args, io), is stored in *action. Returns the arguments, to add the options to.
template <class Args>
std::shared_ptr<Args> BindCommand(CLI::App* sub, CommandIo io, CommandAction* action,
                                  int (*run)(const Args&, CommandIo)) {
  auto args = std::make_shared<Args>();
  sub->callback([=] { *action = [=] { return run(*args, io); }; });
  return args;
}

// The options of every command that runs a scenario over seeds: --seeds (described by
// `seeds_help`), --jobs and the cut-off error's --cutoff-m, with one range and default text each.
inline void AddSeedOptions(CLI::App* sub, const std::string& seeds_help, int* seeds, int* jobs,
                           double* cutoff_m) {
  sub->add_option("--seeds", *seeds, seeds_help)
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--jobs", *jobs, "Threads")->capture_default_str()->check(CLI::Range(1, 1024));
  sub->add_option("--cutoff-m", *cutoff_m,
                  "The cut-off error's c, m: an estimate further off, or none, counts c")
      ->capture_default_str();
}

// Each adds its options to its subcommand `sub` (the name and summary are cli.cpp's table); when
// the subcommand is parsed, it stores its action in *action.
void AddWedgesCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddMeshInfoCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddSimulateCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddPathsCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddLocalizeCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddScoreCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddBenchCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddRunCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddSweepCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddDoaCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddOdasConfigCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddRenderCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddKeysCommand(CLI::App* sub, CommandIo io, CommandAction* action);
void AddLiveCommand(CLI::App* sub, CommandIo io, CommandAction* action);

}  // namespace diffloc
