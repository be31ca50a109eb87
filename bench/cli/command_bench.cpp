// `diffloc bench`: the paper suite — every built-in scenario over seeds, RA-SSL and DA-SSL under
// both presets, the N_d sweep and Table I, written to results/ (DESIGN §8, §9).
#include <cstdio>
#include <memory>

#include "bench/cli/command.h"
#include "bench/eval/parallel.h"
#include "bench/eval/scoring.h"
#include "bench/eval/suite.h"
#include "core/statistics.h"

namespace diffloc {
namespace {

int RunBench(const SuiteOptions& options, const std::string& out, CommandIo io) {
  CheckCutoff(options.cutoff_m);
  const SuiteResults results = RunSuite(options, io.err);
  const std::string md = WriteSuite(results, options, out);
  io.out << md << "\n(" << results.rows.size() << " localizer runs of " << results.scenarios.size()
         << " scenarios × " << options.seeds << " seeds on " << options.jobs << " threads in "
         << FormatNumber(results.seconds, "%.1f") << " s; wrote " << out
         << "/paper_suite.{md,csv,json}, paper_suite_seeds.csv, paper_table.md, nd_sweep.*)\n";
  return 0;
}

}  // namespace

void RegisterBenchCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto options = std::make_shared<SuiteOptions>();
  auto out = std::make_shared<std::string>("results");
  options->jobs = DefaultJobs();
  CLI::App* sub = app.add_subcommand(
      "bench", "Run the paper suite (every built-in scenario, both presets, over seeds)");
  sub->add_option("--scenarios", options->scenarios,
                  "Scenarios to run (built-in names or YAML files; default: every built-in)")
      ->delimiter(',');
  sub->add_option("--seeds", options->seeds, "Seeds per scenario")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--jobs", options->jobs, "Threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  sub->add_option("--nd", options->N_d, "N_d of DA-SSL")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub->add_option("--nd-sweep", options->nd_sweep_scenarios,
                  "Scenarios that also get the N_d sweep 0..--nd-max (those that are run)")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--nd-max", options->nd_sweep_max, "Largest N_d of the sweep")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub->add_option("--cutoff-m", options->cutoff_m,
                  "The cut-off error's c, m: an estimate further off, or none, counts c")
      ->capture_default_str();
  sub->add_option("--out", *out, "Output folder")->capture_default_str();
  sub->callback([=] {
    InstallInterruptHandler();
    options->progress = StderrIsTerminal();
    *action = [=] { return RunBench(*options, *out, io); };
  });
}

}  // namespace diffloc
