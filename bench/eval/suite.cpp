#include "bench/eval/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/eval/parallel.h"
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
  const std::size_t tasks = prepared.size() * options.seeds;
  std::vector<std::vector<SuiteRow>> slots(tasks);
  std::vector<std::optional<std::pair<ArrivalClasses, ArrivalClasses>>> arrivals(tasks);
  std::vector<std::optional<OnsetClasses>> onset_classes(tasks);
  Progress progress(progress_out, "diffloc bench", options.progress);
  ParallelFor(
      tasks, options.jobs,
      [&](std::size_t task) {
        const PreparedScenario& p = prepared[task / options.seeds];
        const int k = static_cast<int>(task % options.seeds);
        const std::uint64_t seed = p.scenario.seed + k;
        std::vector<bool> is_sweep;
        const std::vector<Method> methods =
            SuiteMethods(options, sweep.count(p.scenario.name) > 0, &is_sweep);
        const ExperimentResult r = RunSeed(p, seed, methods, false, options.cutoff_m);
        for (std::size_t m = 0; m < r.runs.size(); ++m) {
          const MethodRun& run = r.runs[m];
          slots[task].push_back({p.scenario.name, p.scenario.frontend, run.preset, seed,
                                 is_sweep[m], MetricsOf(run), run.trace_ms_median,
                                 run.filter_ms_median});
        }
        // What the front end reports out of sight: every hop's directions (issue 5's measure)
        // on the first seed, the onsets' arrivals (issue 11's) on every seed.
        const bool onsets = p.scenario.frontend == "onset";
        if ((k == 0 || onsets) && IsStaticOutOfSight(p.scenario, r.simulation)) {
          const PathFinder finder(p.true_mesh, p.scenario.MakePathOptions());
          const auto paths =
              finder.Find(p.scenario.sources.front().track.At(0), p.scenario.robot.track.At(0));
          const double threshold = OdasReadOptions{}.energy_threshold;
          if (k == 0)
            arrivals[task] = {ClassifyArrivals(r.simulation, paths, threshold),
                              ClassifyArrivals(r.simulation, paths, 0.0)};
          if (onsets) onset_classes[task] = ClassifyOnsets(r.simulation, paths);
        }
      },
      [&](std::size_t done, std::size_t total) { progress.Update(done, total); });
  progress.Finish();
  for (std::size_t t = 0; t < tasks; ++t) {
    out.rows.insert(out.rows.end(), slots[t].begin(), slots[t].end());
    if (arrivals[t]) out.arrivals[prepared[t / options.seeds].scenario.name] = *arrivals[t];
    if (onset_classes[t])
      out.onsets[prepared[t / options.seeds].scenario.name].push_back(*onset_classes[t]);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace diffloc
