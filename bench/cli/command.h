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

// Adds subcommand `name` to `app`: its options fill a fresh Args, and once it is parsed its
// action, run(args, io), is stored in *action. Returns the subcommand, to add the options to, and
// the arguments they fill.
template <class Args>
std::pair<CLI::App*, std::shared_ptr<Args>> AddCommand(CLI::App& app, const std::string& name,
                                                       const std::string& about, CommandIo io,
                                                       CommandAction* action,
                                                       int (*run)(const Args&, CommandIo)) {
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(name, about);
  sub->callback([=] { *action = [=] { return run(*args, io); }; });
  return {sub, args};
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

// Each adds its subcommand to `app`; when the subcommand is parsed, it stores its action in
// *action.
void RegisterWedgesCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterMeshInfoCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterSimulateCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterPathsCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterLocalizeCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterScoreCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterBenchCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterRunCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterSweepCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterDoaCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterOdasConfigCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterRenderCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterKeysCommand(CLI::App& app, CommandIo io, CommandAction* action);
void RegisterLiveCommand(CLI::App& app, CommandIo io, CommandAction* action);

}  // namespace diffloc
