// diffloc: the harness's one runner. The suite, the sweeps and `diffloc run` hand it tasks — a
// prepared scenario, one seed, the methods to localize that seed with — and keep what they need
// of each result (rows, cell files, classifications).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "bench/eval/experiment.h"

namespace diffloc {

struct SeedTask {
  const PreparedScenario* scenario = nullptr;  // outlives the run
  std::uint64_t seed = 0;
  std::vector<Method> methods;
};

struct SeedRunOptions {
  int jobs = 1;
  double cutoff_m = kDefaultCutoffM;  // the cut-off error's c
  std::string label = "diffloc";      // the progress line's
  bool progress = false;              // a progress line on `progress_out`
};

// RunSeed of every task on `jobs` threads. `done(i, result)` runs on the thread that ran task i,
// as soon as it has finished, and must write only task i's own output; it may move from
// `result`. What the tasks give does not depend on `jobs`. The first exception is rethrown, and
// an interrupt stops the run, as ParallelFor does (bench/eval/parallel.h).
void RunSeedTasks(const std::vector<SeedTask>& tasks, const SeedRunOptions& options,
                  std::ostream& progress_out,
                  const std::function<void(std::size_t, ExperimentResult& result)>& done);

}  // namespace diffloc
