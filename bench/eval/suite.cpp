#include "bench/eval/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/eval/seed_runner.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/odas_reader.h"
#include "core/statistics.h"
#include "scenarios/scenario_grid.h"

namespace diffloc {
namespace {

std::vector<Method> SuiteMethods(const SuiteOptions& options, bool nd_sweep,
                                 std::vector<bool>* is_sweep) {
  std::vector<Method> methods;
  for (const std::string& preset : PresetNames()) {
    const LocalizerOptions base = PresetOptions(*ParsePreset(preset));
    for (int N_d : {0, options.N_d}) {
      methods.push_back(MakeMethod(preset, base, N_d));
      is_sweep->push_back(false);
    }
  }
  if (nd_sweep)
    for (const std::string& preset : PresetNames()) {
      const LocalizerOptions base = PresetOptions(*ParsePreset(preset));
      for (int N_d = 0; N_d <= options.nd_sweep_max; ++N_d) {
        methods.push_back(MakeMethod(preset, base, N_d));
        is_sweep->push_back(true);
      }
    }
  return methods;
}

bool IsStaticOutOfSight(const Scenario& s, const SimulationResult& sim) {
  return s.sources.size() == 1 && s.sources.front().track.IsStatic() && s.robot.track.IsStatic() &&
         !sim.truth.empty() && !sim.truth.front().los;
}

}  // namespace

SuiteResults RunSuite(const SuiteOptions& options, std::ostream& progress_out) {
  const auto start = std::chrono::steady_clock::now();
  if (options.seeds < 1) throw InputError("--seeds must be at least 1");
  SuiteResults out;
  std::vector<PreparedScenario> prepared;
  const std::vector<std::string> names =
      options.scenarios.empty() ? BuiltinScenarioNames() : options.scenarios;
  for (const std::string& name : names) {
    prepared.push_back(PrepareScenario(LoadScenario(name)));
    out.scenarios.push_back(prepared.back().scenario);
  }
  const std::set<std::string> sweep(options.nd_sweep_scenarios.begin(),
                                    options.nd_sweep_scenarios.end());
  // One task per (scenario, seed); each fills its own slot, so the order never depends on jobs.
  std::vector<SeedTask> tasks;
  std::vector<std::vector<bool>> is_sweep;  // per task, per method: a run of the N_d sweep
  for (const PreparedScenario& p : prepared)
    for (int k = 0; k < options.seeds; ++k) {
      is_sweep.emplace_back();
      tasks.push_back({&p, p.scenario.seed + k,
                       SuiteMethods(options, sweep.count(p.scenario.name) > 0, &is_sweep.back())});
    }
  std::vector<std::vector<SuiteRow>> slots(tasks.size());
  std::vector<std::optional<std::pair<ArrivalClasses, ArrivalClasses>>> arrivals(tasks.size());
  std::vector<std::optional<OnsetClasses>> onset_classes(tasks.size());
  const SeedRunOptions runner{options.jobs, options.cutoff_m, "diffloc bench", options.progress};
  RunSeedTasks(tasks, runner, progress_out, [&](std::size_t task, const ExperimentResult& r) {
    const PreparedScenario& p = *tasks[task].scenario;
    const std::uint64_t seed = tasks[task].seed;
    for (std::size_t m = 0; m < r.runs.size(); ++m) {
      const MethodRun& run = r.runs[m];
      slots[task].push_back({p.scenario.name, p.scenario.frontend, run.preset, seed,
                             is_sweep[task][m], MetricsOf(run), run.trace_ms_median,
                             run.filter_ms_median});
    }
    // What the front end reports out of sight: every hop's directions (issue 5's measure) on
    // the first seed, the onsets' arrivals (issue 11's) on every seed.
    const bool first = seed == p.scenario.seed;
    const bool onsets = p.scenario.frontend == "onset";
    if ((first || onsets) && IsStaticOutOfSight(p.scenario, r.simulation)) {
      const PathFinder finder(p.true_mesh, p.scenario.MakePathOptions());
      const auto paths =
          finder.Find(p.scenario.sources.front().track.At(0), p.scenario.robot.track.At(0));
      const double threshold = OdasReadOptions{}.energy_threshold;
      if (first)
        arrivals[task] = {ClassifyArrivals(r.simulation, paths, threshold),
                          ClassifyArrivals(r.simulation, paths, 0.0)};
      if (onsets) onset_classes[task] = ClassifyOnsets(r.simulation, paths);
    }
  });
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    out.rows.insert(out.rows.end(), slots[t].begin(), slots[t].end());
    if (arrivals[t]) out.arrivals[prepared[t / options.seeds].scenario.name] = *arrivals[t];
    if (onset_classes[t])
      out.onsets[prepared[t / options.seeds].scenario.name].push_back(*onset_classes[t]);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace diffloc
