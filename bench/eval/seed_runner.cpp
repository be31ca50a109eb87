#include "bench/eval/seed_runner.h"

#include "bench/eval/parallel.h"

namespace diffloc {

void RunSeedTasks(const std::vector<SeedTask>& tasks, const SeedRunOptions& options,
                  std::ostream& progress_out,
                  const std::function<void(std::size_t, ExperimentResult& result)>& done) {
  Progress progress(progress_out, options.label, options.progress);
  ParallelFor(
      tasks.size(), options.jobs,
      [&](std::size_t i) {
        const SeedTask& t = tasks[i];
        ExperimentResult result = RunSeed(*t.scenario, t.seed, t.methods, false, options.cutoff_m);
        done(i, result);
      },
      [&](std::size_t finished, std::size_t total) { progress.Update(finished, total); });
  progress.Finish();
}

}  // namespace diffloc
