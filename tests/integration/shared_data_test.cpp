// Real meshes that nobody on this project made (../shared/data; skipped when absent).
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/localizer.h"
#include "core/mesh_loader.h"
#include "core/ray_caster.h"
#include "core/wedge.h"
#include "core/propagation_paths.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

#define REQUIRE_SHARED_DATA()                               \
  const std::filesystem::path data = testing::SharedData(); \
  if (data.empty()) GTEST_SKIP() << "no ../shared/data folder: " DIFFLOC_SHARED_DATA

TEST(SharedData, InriaMusisIsAClosedTenByTwelveMetreRoom) {
  REQUIRE_SHARED_DATA();
  MeshLoadOptions options;
  options.scale = 1.0 / 500.0;
  MeshLoadSummary summary;
  const Mesh mesh = LoadMesh(data / "INRIA_MUSIS.stl", options, &summary);
  const Vec3 size = mesh.Bounds().sizes();
  EXPECT_NEAR(size.x(), 10.4, 0.05);
  EXPECT_NEAR(size.y(), 12.1, 0.05);
  EXPECT_NEAR(size.z(), 5.0, 0.05);
  EXPECT_TRUE(summary.closed);
  EXPECT_EQ(summary.boundary_edges, 0u);
  EXPECT_EQ(mesh.NumTriangles(), 24u);
  // Normals into the air: from the room's centre every hit surface faces the ray.
  const RayCaster caster(mesh);
  const Vec3 centre = mesh.Bounds().center();
  int facing = 0, hits = 0;
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1),
                        Vec3(0, 0, -1), Vec3(1, 1, 1)}) {
    if (auto hit = caster.ClosestHit({centre, d})) {
      ++hits;
      facing += hit->normal.dot(d) < 0;
    }
  }
  EXPECT_EQ(hits, 7);
  EXPECT_EQ(facing, hits);
}

TEST(SharedData, CopyroomScanLoadsWithOpenEdgesAndWedges) {
  REQUIRE_SHARED_DATA();
  MeshLoadSummary summary;
  const Mesh mesh = LoadMesh(data / "copyroom_c2000_opt.ply", {}, &summary);
  EXPECT_GT(mesh.NumTriangles(), 25000u);
  EXPECT_GT(summary.boundary_edges, 1000u);     // README: about 2,700
  EXPECT_GT(summary.non_manifold_edges, 100u);  // README: about 460
  EXPECT_FALSE(summary.closed);
  const Vec3 size = mesh.Bounds().sizes();
  EXPECT_GT(size.maxCoeff(), 3.0);
  EXPECT_LT(size.maxCoeff(), 6.0);
  const auto wedges = ExtractWedges(mesh);
  EXPECT_GT(wedges.size(), 0u);
  for (const Wedge& w : wedges) {
    EXPECT_GT(w.n, 1.0);
    EXPECT_LE(w.n, 2.0);
    EXPECT_TRUE(w.a.allFinite() && w.b.allFinite());
  }
}

TEST(SharedData, CopyroomScanRunsOrderThreeOnFittedReflectorsAndRefusesAnOverlongSearch) {
  REQUIRE_SHARED_DATA();
  Mesh mesh = LoadMesh(data / "copyroom_c2000_opt.ply");
  for (std::string& name : mesh.material_names) name = "plaster";  // a scan names none
  // Order 3 with fitted reflectors: the facing pruning keeps the search finite (it was refused
  // before: 122 reflectors and 58 wedges would have been about 5.9 million sequences).
  PathOptions fitted;
  fitted.surface_tolerance_m = kNoisySurfaceToleranceM;
  const PathFinder finder(mesh, fitted);
  EXPECT_LT(finder.SearchSize(), PathFinder::kMaxPathSequences);
  EXPECT_GT(finder.polygons().size(), 20u);
  const auto scan_paths = finder.Find(Vec3(0.5, 1.0, 0.0), Vec3(0.5, -0.5, 0.0));
  ASSERT_GT(scan_paths.size(), 100u);
  EXPECT_EQ(scan_paths.front().kind, "direct");
  EXPECT_NEAR(scan_paths.front().length_m, 1.5, 1e-9);
  int third_order = 0;
  for (const PropagationPath& p : scan_paths) third_order += p.order == 3;
  EXPECT_GT(third_order, 0);
  // A search that would not finish is a clear error instead of a hang.
  PathOptions overlong = fitted;
  overlong.max_order = 6;
  try {
    PathFinder refused(mesh, overlong);
    ADD_FAILURE() << "accepted, " << refused.SearchSize() << " sequences";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sequences"), std::string::npos) << e.what();
  }
  PathOptions first_order;
  first_order.max_order = 1;
  first_order.max_diffractions = 0;
  const auto paths = PathFinder(mesh, first_order).Find(Vec3(0.5, 1.0, 0.0), Vec3(0.5, -0.5, 0.0));
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.front().kind, "direct");
  // The localizer traces on the scan with its real edges: scan noise makes 6,189 edges sharper
  // than θ_W, of which about 700 are 0.1 m long or more (min_length_m) and fewer than 100 also
  // have both faces at least 5 cm deep (min_face_depth_m).
  Localizer localizer(mesh, {});
  std::vector<WorldDirection> directions;
  for (const PropagationPath& p : paths) directions.push_back({p.arrival_dir, 1.0});
  for (int w = 0; w < 20; ++w) localizer.Step(0.2 * w, Vec3(0.5, -0.5, 0.0), directions);
  EXPECT_GT(localizer.tracer().wedges().size(), 30u);
  EXPECT_LT(localizer.tracer().wedges().size(), 100u);
  for (const Wedge& w : localizer.tracer().wedges()) EXPECT_GE(w.Length(), 0.1);
  WedgeOptions long_ones;
  long_ones.min_face_depth_m = 0;
  EXPECT_GT(ExtractWedges(mesh, long_ones).size(), 500u);
  EXPECT_LT(ExtractWedges(mesh, long_ones).size(), 1000u);
  WedgeOptions every;
  every.min_length_m = every.min_face_depth_m = 0;
  EXPECT_GT(ExtractWedges(mesh, every).size(), 5000u);
}

TEST(SharedData, SimpleRoomGlbLoads) {
  REQUIRE_SHARED_DATA();
  MeshLoadOptions options;
  options.up_axis = UpAxis::kY;  // glTF is y-up
  MeshLoadSummary summary;
  const Mesh mesh = LoadMesh(data / "simple_room.glb", options, &summary);
  EXPECT_GT(mesh.NumTriangles(), 12u * 7 - 1);
  EXPECT_GE(summary.components, 7);
  EXPECT_GT(mesh.Bounds().sizes().minCoeff(), 0.5);
}

}  // namespace
}  // namespace diffloc
