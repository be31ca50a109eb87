// Google Benchmark: the forward simulator (reported, never asserted).
#include <benchmark/benchmark.h>

#include "scenarios/room_builder.h"
#include "scenarios/scenario.h"
#include "scenarios/simulation.h"
#include "sim/propagation_paths.h"

namespace diffloc {
namespace {

void BM_PathsPaperRoomOrder3(benchmark::State& state) {
  const PathFinder finder(BuildRoomMesh(PaperRoom()));
  std::size_t count = 0;
  for (auto _ : state) {
    const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
    count = paths.size();
    benchmark::DoNotOptimize(paths.data());
  }
  state.counters["paths"] = static_cast<double>(count);
}
BENCHMARK(BM_PathsPaperRoomOrder3)->Unit(benchmark::kMillisecond);

void BM_SimulateMovingClap(benchmark::State& state) {
  const Scenario scenario = LoadScenario("moving-clap");
  const Mesh mesh = TrueMesh(scenario);
  for (auto _ : state) benchmark::DoNotOptimize(Simulate(scenario, mesh).frames.size());
}
BENCHMARK(BM_SimulateMovingClap)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace diffloc
