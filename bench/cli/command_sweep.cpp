// `diffloc sweep`: a grid over localizer, front-end and scenario keys, resumable and shardable
// (DESIGN §9; bench/sweep.h).
#include <memory>

#include "bench/cli/command.h"
#include "bench/eval/parallel.h"
#include "bench/eval/scoring.h"
#include "bench/eval/sweep.h"
#include "core/error.h"

namespace diffloc {
namespace {

struct SweepArgs {
  std::vector<std::string> scenarios, params, merge;
  int seeds = 10;
  int jobs = 1;
  std::string shard, preset = "diffloc", out;
  int N_d = 5;
  double cutoff_m = kDefaultCutoffM;
};

int RunSweepCommand(const SweepArgs& args, CommandIo io) {
  if (!args.merge.empty()) {
    if (!args.scenarios.empty() || !args.params.empty())
      throw InputError("sweep --merge takes folders only (no scenarios or --param)");
    const std::filesystem::path out = args.out.empty() ? args.merge.front() : args.out;
    MergeSweeps({args.merge.begin(), args.merge.end()}, out);
    io.out << "merged " << args.merge.size() << " folder(s) into " << out.string()
           << "/sweep.{csv,md}\n";
    return 0;
  }
  if (args.scenarios.empty()) throw InputError("sweep: give SCENARIO[,…] or --merge DIR…");
  if (args.out.empty()) throw InputError("sweep: --out DIR is required");
  SweepSpec spec;
  spec.scenarios = args.scenarios;
  for (const std::string& p : args.params) spec.params.push_back(ParseSweepParam(p));
  spec.seeds = args.seeds;
  spec.preset = args.preset;
  spec.N_d = args.N_d;
  CheckCutoff(args.cutoff_m);
  spec.cutoff_m = args.cutoff_m;
  SweepRunOptions options;
  options.jobs = args.jobs;
  if (!args.shard.empty()) ParseShard(args.shard, &options.shard_index, &options.shard_count);
  options.progress = StderrIsTerminal();
  const SweepSummary s = RunSweep(spec, options, args.out, io.err);
  io.out << "sweep: " << s.cells << " cells";
  if (options.shard_count > 1)
    io.out << " in shard " << options.shard_index << "/" << options.shard_count;
  io.out << ", " << s.ran << " run, " << s.skipped << " already done\n";
  if (s.complete) {
    io.out << "wrote " << args.out << "/sweep.{csv,md}\n";
  } else {
    io.out << "other shards' cells are still missing: run them, then `diffloc sweep --merge "
           << args.out << " …`\n";
  }
  return 0;
}

}  // namespace

void AddSweepCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<SweepArgs>();
  args->jobs = DefaultJobs();
  sub->add_option("scenarios", args->scenarios, "SCENARIO[,…]: built-in names or YAML files")
      ->delimiter(',');
  sub->add_option("--param", args->params,
                  "key=v1,v2,… (repeatable): a localizer key, frontend=KIND,… (each scenario "
                  "heard through each front end) or a dotted scenario key");
  AddSeedOptions(sub, "Seeds per cell", &args->seeds, &args->jobs, &args->cutoff_m);
  sub->add_option("--shard", args->shard, "Run slice i of N (0 <= i < N) of the grid");
  sub->add_option("--preset", args->preset, "The localizer's base preset (paper | diffloc)")
      ->capture_default_str();
  sub->add_option("--nd", args->N_d, "DA-SSL's N_d when N_d is not swept")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub->add_option("--merge", args->merge, "Join the slices in these folders")->expected(1, -1);
  sub->add_option("--out", args->out, "Output folder (for --merge: default the first folder)");
  sub->callback([=] {
    InstallInterruptHandler();
    *action = [=] { return RunSweepCommand(*args, io); };
  });
}

}  // namespace diffloc
