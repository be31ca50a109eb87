// Google Benchmark: mesh loading, wedge extraction and ray casting (reported, never asserted).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "core/mesh_export.h"
#include "core/mesh_loader.h"
#include "core/random_vec3.h"
#include "core/ray_caster.h"
#include "core/wedge.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

// The paper room and its reconstruction are written once to a temp file so that loading goes
// through assimp like any user's mesh.
std::filesystem::path ExportedOnce(const std::string& name, const Mesh& mesh) {
  const auto path = std::filesystem::temp_directory_path() / ("diffloc-bench-" + name);
  if (!std::filesystem::exists(path)) ExportMesh(mesh, path);
  return path;
}

void LoadAndExtract(benchmark::State& state, const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("missing " + path.string()).c_str());
    return;
  }
  std::size_t wedges = 0, triangles = 0;
  for (auto _ : state) {
    const Mesh mesh = LoadMesh(path);
    const auto w = ExtractWedges(mesh);
    wedges = w.size();
    triangles = mesh.NumTriangles();
    benchmark::DoNotOptimize(w.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["wedges"] = static_cast<double>(wedges);
}

void BM_LoadAndWedges_PaperRoom(benchmark::State& state) {
  LoadAndExtract(state, ExportedOnce("paper.ply", BuildRoomMesh(PaperRoom())));
}
void BM_LoadAndWedges_PaperReconstructed(benchmark::State& state) {
  LoadAndExtract(state, ExportedOnce("paper-recon.ply", BuildReconstructedRoomMesh(PaperRoom())));
}
void BM_LoadAndWedges_Copyroom(benchmark::State& state) {
  LoadAndExtract(state, std::filesystem::path(DIFFLOC_SHARED_DATA) / "copyroom_c2000_opt.ply");
}
BENCHMARK(BM_LoadAndWedges_PaperRoom)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndWedges_PaperReconstructed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndWedges_Copyroom)->Unit(benchmark::kMillisecond);

std::vector<Ray> RandomRays(int count) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Ray> rays;
  while (static_cast<int>(rays.size()) < count) {
    const Vec3 o(3.5 + 3 * u(rng), 1.5 + u(rng), 1.5 + 1.2 * u(rng));
    rays.push_back({o, DrawVec3(u, rng)});
  }
  return rays;
}

void BM_ClosestHitBatch10k(benchmark::State& state) {
  const RayCaster caster(BuildReconstructedRoomMesh(PaperRoom()));
  const auto rays = RandomRays(10000);
  for (auto _ : state) benchmark::DoNotOptimize(caster.ClosestHits(rays));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(rays.size()));
}
BENCHMARK(BM_ClosestHitBatch10k)->Unit(benchmark::kMicrosecond);

void BM_OcclusionBatch10k(benchmark::State& state) {
  const RayCaster caster(BuildReconstructedRoomMesh(PaperRoom()));
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (const Ray& r : RandomRays(10000)) segments.push_back({r.origin, Vec3(3.5, 5.4, 1.2)});
  for (auto _ : state) benchmark::DoNotOptimize(caster.OccludedBatch(segments));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(segments.size()));
}
BENCHMARK(BM_OcclusionBatch10k)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace diffloc
