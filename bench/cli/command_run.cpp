// `diffloc run SCENARIO`: one scenario end to end over seeds — simulate, localize, score — with a
// one-screen summary (DESIGN §9).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "bench/cli/command.h"
#include "bench/eval/experiment.h"
#include "bench/eval/parallel.h"
#include "bench/eval/run_metrics.h"
#include "bench/eval/seed_runner.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/statistics.h"
#include "scenarios/localizer_params.h"

namespace diffloc {
namespace {

struct RunArgs {
  std::string scenario, preset = "diffloc", params, out;
  std::optional<int> N_d;
  int seeds = 10;
  int jobs = 1;
  double cutoff_m = kDefaultCutoffM;
};

int RunScenario(const RunArgs& args, CommandIo io) {
  CheckCutoff(args.cutoff_m);
  const Preset preset = PresetFromName(args.preset, "--preset");
  const PreparedScenario prepared = PrepareScenario(LoadScenario(args.scenario));
  const Scenario& s = prepared.scenario;
  // The scene's speed of sound, unless the parameter file names one (params-*.yaml records it).
  LocalizerOptions base = PresetOptions(preset);
  base.filter.speed_of_sound = s.SpeedOfSound();
  OdasReadOptions odas;
  if (!args.params.empty()) LoadLocalizerParams(args.params, &base, &odas, preset);
  std::vector<Method> methods;
  for (int nd : args.N_d ? std::vector<int>{*args.N_d} : std::vector<int>{0, base.tracer.N_d}) {
    methods.push_back(MakeMethod(args.preset, base, nd));
    methods.back().energy_threshold = odas.energy_threshold;
    methods.back().scene_speed_of_sound = false;  // applied above, under the file
  }
  std::vector<SeedTask> tasks;
  for (int k = 0; k < args.seeds; ++k) tasks.push_back({&prepared, s.seed + k, methods});
  std::vector<ExperimentResult> results(args.seeds);
  RunSeedTasks(tasks, {args.jobs, args.cutoff_m, "diffloc run", StderrIsTerminal()}, io.err,
               [&](std::size_t k, ExperimentResult& r) { results[k] = std::move(r); });

  // The summary: one line per seed, then the median and interquartile range.
  const bool several = s.sources.size() > 1;
  io.out << s.name << " (" << s.frontend << " front end, " << s.duration_s << " s";
  if (several) io.out << ", " << s.sources.size() << " sources";
  io.out << "), preset " << args.preset << ", " << args.seeds
         << " seed(s); cut-off error c = " << FormatNumber(args.cutoff_m) << " m"
         << (several ? " (with several sources: OSPA, order 1, per window)" : "") << "\n";
  io.out << "  seed";
  for (const Method& m : methods)
    io.out << "  " << m.name << " (N_d=" << m.options.tracer.N_d << "): cut-off / error / est.";
  io.out << "\n";
  std::vector<std::vector<double>> cutoff(methods.size()), l2(methods.size()), nlos(methods.size()),
      est(methods.size());
  for (const ExperimentResult& r : results) {
    io.out << "  " << FormatField(static_cast<double>(r.seed), "%4.0f");
    for (std::size_t m = 0; m < r.runs.size(); ++m) {
      const Score& sc = r.runs[m].score;
      cutoff[m].push_back(sc.cutoff_error_m);
      l2[m].push_back(sc.mean_l2_m);
      nlos[m].push_back(sc.mean_l2_nlos_m);
      est[m].push_back(sc.fraction_estimated);
      const std::string cell = FormatNumber(sc.cutoff_error_m) + " / " +
                               FormatNumber(sc.mean_l2_m) + " / " +
                               FormatNumber(100 * sc.fraction_estimated, "%.0f%%");
      io.out << "  " << std::string(cell.size() < 38 ? 38 - cell.size() : 0, ' ') << cell;
    }
    io.out << "\n";
  }
  for (std::size_t m = 0; m < methods.size(); ++m)
    io.out << methods[m].name << ": cut-off error " << FormatSpread(SpreadOf(cutoff[m]))
           << " m (median [IQR] over seeds); mean error " << FormatSpread(SpreadOf(l2[m]))
           << " m over the windows with an estimate (seeds with one: " << SpreadOf(l2[m]).n << "/"
           << args.seeds << "), NLOS " << FormatSpread(SpreadOf(nlos[m])) << " m; estimated "
           << FormatNumber(100 * SpreadOf(est[m]).median, "%.0f %%") << " of active windows\n";
  // With several sources: each one's error after each window's optimal assignment.
  for (std::size_t m = 0; several && m < methods.size(); ++m) {
    io.out << methods[m].name << " per source (min(error, c) after assignment, c unassigned):";
    for (std::size_t k = 0; k < s.sources.size(); ++k) {
      std::vector<double> e, assigned;
      for (const ExperimentResult& r : results) {
        const std::vector<Score::PerSource>& per = r.runs[m].score.per_source;
        if (k >= per.size() || per[k].active_windows == 0) continue;
        e.push_back(per[k].cutoff_error_m);
        assigned.push_back(static_cast<double>(per[k].assigned_windows) / per[k].active_windows);
      }
      io.out << (k ? ";" : "") << " " << k << " (" << s.sources[k].signal << ") "
             << FormatSpread(SpreadOf(e)) << " m, assigned in "
             << FormatNumber(100 * SpreadOf(assigned).median, "%.0f %%") << " of its windows";
    }
    io.out << "\n";
  }
  // Why a forward-scored run is off (issue 23): does the model prefer the truth or the estimate?
  for (std::size_t m = 0; m < methods.size(); ++m) {
    std::vector<double> gap, truth_above;
    for (const ExperimentResult& r : results) {
      const std::vector<double>& g = r.runs[m].forward_gaps;
      if (g.empty()) continue;
      gap.push_back(SpreadOf(g).median);
      truth_above.push_back(
          static_cast<double>(std::count_if(g.begin(), g.end(), [](double v) { return v > 0; })) /
          static_cast<double>(g.size()));
    }
    if (gap.empty()) continue;
    io.out << methods[m].name << ": forward score of the truth minus the estimate's "
           << FormatSpread(SpreadOf(gap))
           << " log units (median over windows, then median [IQR] over seeds); the truth scores "
              "higher in "
           << FormatNumber(100 * SpreadOf(truth_above).median, "%.0f %%")
           << " of the windows (higher: the filter missed it; lower: the model prefers the "
              "estimate)\n";
  }
  if (methods.size() == 2 && SpreadOf(l2[0]).n > 0 && SpreadOf(l2[1]).n > 0)
    io.out << "improvement e_RA / e_DA - 1 (medians of the mean error): "
           << FormatNumber(100 * (SpreadOf(l2[0]).median / SpreadOf(l2[1]).median - 1), "%.0f %%")
           << "\n";

  if (!args.out.empty()) {
    const std::filesystem::path dir = args.out;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create folder: " + ec.message());
    std::string summary = "scenario,preset,seed," + MetricsCsvHeader() + "\n";
    for (const ExperimentResult& r : results) {
      const std::filesystem::path seed_dir = dir / ("seed-" + std::to_string(r.seed));
      std::filesystem::create_directories(seed_dir, ec);
      if (ec) throw InputError(seed_dir.string() + ": cannot create folder: " + ec.message());
      WriteFileAtomically(seed_dir / "truth.csv", TruthToCsv(r.simulation.truth));
      for (const MethodRun& run : r.runs) {
        WriteFileAtomically(seed_dir / ("estimates-" + run.method + ".csv"),
                            EstimatesToCsv(run.estimates));
        summary += s.name + "," + args.preset + "," + std::to_string(r.seed) + "," +
                   MetricsCsvRow(MetricsOf(run)) + "\n";
      }
    }
    WriteFileAtomically(dir / "summary.csv", summary);
    // What ran, resolved: the scenario and each method's parameter file (its seed is the
    // filter's base; each run draws its own stream from the scenario's seed).
    WriteFileAtomically(dir / "scenario.yaml", ScenarioToYaml(s));
    OdasReadOptions method_odas = odas;
    for (const Method& m : methods) {
      method_odas.energy_threshold = m.energy_threshold;
      WriteFileAtomically(dir / ("params-" + m.name + ".yaml"),
                          LocalizerParamsToYaml(m.options, method_odas));
    }
    io.out << "wrote " << dir.string()
           << "/summary.csv, scenario.yaml, params-*.yaml and seed-*/{truth,estimates-*}.csv\n";
  }
  return 0;
}

}  // namespace

void AddRunCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<RunArgs>();
  args->jobs = DefaultJobs();
  sub->add_option("scenario", args->scenario, "A built-in name or a YAML file")->required();
  sub->add_option("--preset", args->preset, "paper | diffloc")->capture_default_str();
  sub->add_option("--nd", args->N_d, "Only this N_d (default: RA-SSL N_d = 0 and DA-SSL N_d = 5)")
      ->check(CLI::Range(0, 100));
  sub->add_option("--params", args->params, "Localizer parameters (YAML) over the preset");
  AddSeedOptions(sub, "Seeds", &args->seeds, &args->jobs, &args->cutoff_m);
  sub->add_option("--out", args->out, "Write per-seed estimates and truth here");
  sub->callback([=] {
    InstallInterruptHandler();
    *action = [=] { return RunScenario(*args, io); };
  });
}

}  // namespace diffloc
