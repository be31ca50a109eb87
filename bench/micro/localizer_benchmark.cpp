// Google Benchmark: the localizer per 200 ms window of static-clap-nlos (reported, not asserted).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <random>

#include "bench/eval/experiment.h"
#include "core/forward_scoring.h"
#include "core/free_space.h"
#include "core/localizer.h"
#include "core/mesh_loader.h"
#include "core/random_vec3.h"
#include "scenarios/localizer_preset.h"
#include "sim/odas_writer.h"

namespace diffloc {
namespace {

// The windows with sound of static-clap-nlos, directions in the world frame (built once).
struct Windows {
  Mesh mesh;
  Vec3 array;
  std::vector<std::vector<WorldDirection>> windows;
};

const Windows& ClapWindows() {
  static const Windows w = [] {
    Windows out;
    const Scenario s = LoadScenario("static-clap-nlos");
    const SimulationResult sim = Simulate(s, TrueMesh(s));
    const auto hops = ParseOdasSsl(WriteOdasSsl(sim.observed.hops, 4), "bench", {});
    out.mesh = LocalizerMesh(s);
    out.array = sim.poses.front().pose.position;
    std::vector<WorldDirection> current;
    long long window = 0;
    for (const OdasHop& h : hops) {
      const long long k = static_cast<long long>(h.time_s / 0.2);
      if (k != window) {
        if (!current.empty()) out.windows.push_back(current);
        current.clear();
        window = k;
      }
      for (const ArrayDirection& d : h.directions)
        current.push_back({d.direction, d.energy, std::nullopt, -1});
    }
    return out;
  }();
  return w;
}

// The copyroom scan from ../shared/data with the array at (0.5, 0.2, 0.3) in it, normals into the
// air from there; nothing (and the benchmark marked skipped) when the file is not there.
struct CopyroomScene {
  Mesh mesh;
  Vec3 array{0.5, 0.2, 0.3};
};
std::optional<CopyroomScene> CopyroomScan(benchmark::State& state) {
  const auto path = std::filesystem::path(DIFFLOC_SHARED_DATA) / "copyroom_c2000_opt.ply";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("missing " + path.string()).c_str());
    return std::nullopt;
  }
  CopyroomScene scene;
  MeshLoadOptions load;
  load.orientation.interior_point = scene.array;
  scene.mesh = LoadMesh(path, load);
  return scene;
}

// n points drawn uniformly in `box` (seed 1) that lie in the air and at least `min_distance` from
// `away_from`: a window's particles for the forward benchmarks.
std::vector<Vec3> ParticlesInAir(const RayCaster& caster, const Box3& box, std::size_t n,
                                 const Vec3& away_from, double min_distance) {
  std::vector<Vec3> particles;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (particles.size() < n) {
    const Vec3 x = box.min() + (box.max() - box.min()).cwiseProduct(DrawVec3(u, rng));
    if ((x - away_from).norm() >= min_distance && InFreeSpace(caster, x)) particles.push_back(x);
  }
  return particles;
}

void BM_TracePerWindow(benchmark::State& state) {
  const Windows& w = ClapWindows();
  TracerOptions options;
  options.N_d = static_cast<int>(state.range(0));
  const BackwardTracer tracer(w.mesh, options);
  TraceCounts counts;
  std::size_t i = 0, traced = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracer.Trace(w.array, w.windows[i++ % w.windows.size()], &counts));
    ++traced;
  }
  state.counters["direct"] = static_cast<double>(counts.direct) / traced;
  state.counters["reflection"] = static_cast<double>(counts.reflection) / traced;
  state.counters["diffraction"] = static_cast<double>(counts.diffraction) / traced;
}
BENCHMARK(BM_TracePerWindow)->Arg(0)->Arg(5)->Unit(benchmark::kMicrosecond);

// The same windows traced (N_d = 5) in the real copyroom scan from (0.5, 0.2, 0.3) — the cost of
// a noisy scan's wedges (issue 13, item 8) beside BM_TracePerWindow/5 in the paper room.
void BM_TracePerWindow_CopyroomScan(benchmark::State& state) {
  const std::optional<CopyroomScene> scan = CopyroomScan(state);
  if (!scan) return;
  const Mesh& mesh = scan->mesh;
  const Vec3& array = scan->array;
  const Windows& w = ClapWindows();
  TracerOptions options;  // Arg 1: the defaults; 0: without the face-depth check
  if (state.range(0) == 0) options.wedges.min_face_depth_m = 0;
  const BackwardTracer tracer(mesh, options);
  TraceCounts counts;
  std::size_t i = 0, traced = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracer.Trace(array, w.windows[i++ % w.windows.size()], &counts));
    ++traced;
  }
  state.counters["wedges"] = static_cast<double>(tracer.wedges().size());
  state.counters["diffraction"] = static_cast<double>(counts.diffraction) / traced;
}
BENCHMARK(BM_TracePerWindow_CopyroomScan)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_FilterPerWindow(benchmark::State& state) {
  const Windows& w = ClapWindows();
  const BackwardTracer tracer(w.mesh, {});
  std::vector<std::vector<RayPathTree>> trees;
  for (const auto& dirs : w.windows) trees.push_back(tracer.Trace(w.array, dirs));
  ParticleFilterOptions options;
  options.N_p = static_cast<int>(state.range(0));
  ParticleFilter filter(w.mesh.Bounds(), tracer.shared_caster(), options, 1);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(filter.Update(trees[i++ % trees.size()], w.array));
}
BENCHMARK(BM_FilterPerWindow)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// One whole window (tracing + filter, N_d = 5, 100 particles) under each preset: 0 = paper,
// 1 = diffloc (the default). DESIGN §10's budget is 0.1 ms.
void BM_WindowPerPreset(benchmark::State& state) {
  const Windows& w = ClapWindows();
  const Preset preset = state.range(0) == 0 ? Preset::kPaper : Preset::kDiffloc;
  Localizer localizer(w.mesh, PresetOptions(preset));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(localizer.Step(0.2 * i, w.array, w.windows[i % w.windows.size()]));
    ++i;
  }
  state.SetLabel(PresetName(preset));
}
BENCHMARK(BM_WindowPerPreset)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Counters of a forward benchmark: the mesh's elements, the sequences prepared on the array's
// side, and the valid paths and scored (predicted) arrivals per particle (over the first 20
// particles, outside the timed loop).
void ReportForwardCounts(const ForwardModel& model, const Vec3& array,
                         const std::vector<Vec3>& particles,
                         const std::vector<ObservedArrival>& observed, benchmark::State& state) {
  const ForwardWindow window(model, array, observed, {});
  const std::size_t counted = std::min<std::size_t>(particles.size(), 20);
  double paths = 0, arrivals = 0;
  for (std::size_t i = 0; i < counted; ++i) {
    paths += static_cast<double>(window.Paths(particles[i]).size());
    arrivals += static_cast<double>(window.Predict(particles[i]).size());
  }
  const double n = static_cast<double>(counted);
  state.counters["reflectors"] = static_cast<double>(model.paths().polygons().size());
  state.counters["wedges"] = static_cast<double>(model.paths().wedges().size());
  state.counters["sequences"] = static_cast<double>(window.sequences());
  state.counters["paths"] = paths / n;
  state.counters["arrivals"] = arrivals / n;
}

// One window's forward scoring (DESIGN §5.6) with `options`: the array's side built once, then
// every particle's predicted arrivals and score, on the paper room's reconstruction of
// static-clap-nlos; arg 0 of `state`: particles.
void RunForwardWindow(const ForwardOptions& options, benchmark::State& state) {
  const Windows& w = ClapWindows();
  const BackwardTracer tracer(w.mesh, {});
  const ForwardModel model(w.mesh, options, 343.0);
  const std::vector<Vec3> particles =
      ParticlesInAir(*tracer.shared_caster(), w.mesh.Bounds(),
                     static_cast<std::size_t>(state.range(0)), w.array, 0.0);
  std::size_t i = 0;
  for (auto _ : state) {
    std::vector<ObservedArrival> observed;
    for (const RayPathTree& t : tracer.Trace(w.array, w.windows[i++ % w.windows.size()]))
      observed.push_back({t.direction, t.energy, std::nullopt});
    const ForwardWindow window(model, w.array, std::move(observed), {});
    double sum = 0;
    for (const Vec3& x : particles) sum += window.LogLikelihood(x);
    benchmark::DoNotOptimize(sum);
  }
  ReportForwardCounts(model, w.array, particles, {}, state);
}

// Arg 0: particles; arg 1: the predicted paths' order (1–3; ≤ 2 reflections); arg 2:
// diffractions (two of them at any order).
void BM_ForwardWindow(benchmark::State& state) {
  ForwardOptions options;
  options.max_order = static_cast<int>(state.range(1));
  options.max_diffractions = static_cast<int>(state.range(2));
  RunForwardWindow(options, state);
}
BENCHMARK(BM_ForwardWindow)
    ->Args({100, 3, 1})
    ->Args({300, 3, 1})
    ->Args({100, 2, 1})
    ->Args({100, 1, 1})
    ->Args({100, 3, 2})
    ->Args({300, 3, 2})
    ->Unit(benchmark::kMillisecond);

// Order 3 with one diffraction, and the double diffraction round two edges alone (two
// diffractions only up to order 2: `forward_max_order_two_diffractions: 2`). Arg: particles.
void BM_ForwardWindow_DoubleDiffractionOrder2(benchmark::State& state) {
  ForwardOptions options;
  options.max_diffractions = 2;
  options.max_order_two_diffractions = 2;
  RunForwardWindow(options, state);
}
BENCHMARK(BM_ForwardWindow_DoubleDiffractionOrder2)->Arg(100)->Unit(benchmark::kMillisecond);

// The same on the copyroom scan from (0.5, 0.2, 0.3), 100 particles, order 3: one iteration per
// repetition (seconds; the cost is linear in the particles, as BM_ForwardWindow shows).
void BM_ForwardWindow_CopyroomScan(benchmark::State& state) {
  const std::optional<CopyroomScene> scan = CopyroomScan(state);
  if (!scan) return;
  const Mesh& mesh = scan->mesh;
  const Vec3& array = scan->array;
  const Windows& w = ClapWindows();
  const ForwardModel model(mesh, {}, 343.0);
  const std::vector<Vec3> particles = ParticlesInAir(
      RayCaster(mesh), mesh.Bounds(), static_cast<std::size_t>(state.range(0)), array, 0.5);
  std::vector<ObservedArrival> observed;
  for (const WorldDirection& d : w.windows.front()) observed.push_back({d.direction, d.energy, {}});
  for (auto _ : state) {
    const ForwardWindow window(model, array, observed, {});
    double sum = 0;
    for (const Vec3& x : particles) sum += window.LogLikelihood(x);
    benchmark::DoNotOptimize(sum);
  }
  ReportForwardCounts(model, array, particles, observed, state);
}
BENCHMARK(BM_ForwardWindow_CopyroomScan)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace diffloc
