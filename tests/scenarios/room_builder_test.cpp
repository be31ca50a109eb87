#include "scenarios/room_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/mesh_export.h"
#include "core/mesh_loader.h"
#include "core/mesh_topology.h"
#include "core/wedge.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

double SignedVolume(const Mesh& mesh) {
  double v = 0;
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t)
    v += mesh.Vertex(t, 0).dot(mesh.Vertex(t, 1).cross(mesh.Vertex(t, 2))) / 6.0;
  return v;
}

TEST(RoomBuilder, PaperRoomIsWatertightWithNormalsIntoTheAir) {
  const BoxRoom room = PaperRoom();
  const Mesh mesh = BuildRoomMesh(room);
  const MeshTopology topo = BuildTopology(mesh);
  EXPECT_TRUE(topo.IsClosed());
  EXPECT_EQ(topo.num_components, 1);
  // Floor 8 cells, ceiling 9, walls 4 x 3, obstacle top 1 + sides 4: 34 quads.
  EXPECT_EQ(mesh.NumTriangles(), 68u);
  // Normals into the air: the enclosed air volume, room minus box, comes out negative.
  EXPECT_NEAR(SignedVolume(mesh), -(7.0 * 7.0 * 3.0 - 1.6 * 0.8 * 2.0), 1e-9);
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t) {
    const Vec3 probe = mesh.Centroid(t) + 0.01 * mesh.normals[t];
    EXPECT_TRUE(Box3(Vec3::Zero(), room.size).contains(probe));
    EXPECT_FALSE(room.obstacles[0].Bounds().contains(probe));
  }
}

TEST(RoomBuilder, ReconstructionIsFineJitteredAndStillClosed) {
  const BoxRoom room = PaperRoom();
  ReconstructionOptions options;
  const Mesh truth = BuildRoomMesh(room);
  const Mesh mesh = BuildReconstructedRoomMesh(room, options);
  EXPECT_TRUE(BuildTopology(mesh).IsClosed());
  EXPECT_GT(mesh.NumTriangles(), 30 * truth.NumTriangles());
  // Jitter: every vertex off its true plane by a few sigma at most, but not all on it.
  double max_off = 0, mean_sq = 0;
  for (const Vec3& v : mesh.vertices) {
    const double off = std::min(
        {std::abs(v.x()), std::abs(v.x() - 7), std::abs(v.y()), std::abs(v.y() - 7),
         std::abs(v.z()), std::abs(v.z() - 3), std::abs(v.x() - 2.7), std::abs(v.x() - 4.3),
         std::abs(v.y() - 3.1), std::abs(v.y() - 3.9), std::abs(v.z() - 2.0)});
    max_off = std::max(max_off, off);
    mean_sq += off * off;
  }
  EXPECT_LT(max_off, 6 * options.jitter_m);
  EXPECT_GT(std::sqrt(mean_sq / mesh.vertices.size()), 0.3 * options.jitter_m);
  // Same seed, same mesh; another seed, another mesh.
  const Mesh again = BuildReconstructedRoomMesh(room, options);
  EXPECT_EQ(again.vertices, mesh.vertices);
  options.seed = 99;
  EXPECT_NE(BuildReconstructedRoomMesh(room, options).vertices, mesh.vertices);
}

TEST(RoomBuilder, HolesOpenTheMesh) {
  ReconstructionOptions options;
  options.holes = 3;
  const Mesh mesh = BuildReconstructedRoomMesh(PaperRoom(), options);
  EXPECT_GT(BuildTopology(mesh).num_boundary_edges, 0u);
}

TEST(RoomBuilder, ExportsObjAndPlyThatLoadBack) {
  testing::TempDir dir;
  const Mesh mesh = BuildReconstructedRoomMesh(PaperRoom());
  for (const char* name : {"recon.obj", "recon.ply"}) {
    ExportMesh(mesh, dir / name);
    MeshLoadSummary summary;
    const Mesh loaded = LoadMesh(dir / name, {}, &summary);
    EXPECT_EQ(loaded.NumTriangles(), mesh.NumTriangles()) << name;
    EXPECT_TRUE(summary.closed) << name;
  }
}

TEST(RoomBuilder, RejectsInvalidRooms) {
  BoxRoom room = PaperRoom();
  room.obstacles[0].size.z() = 3.5;  // through the ceiling
  EXPECT_THROW(BuildRoomMesh(room), InputError);
  room = PaperRoom();
  room.obstacles[0].center_xy.x() = 0.5;  // through the wall
  EXPECT_THROW(BuildRoomMesh(room), InputError);
  room = PaperRoom();
  room.obstacles.push_back(room.obstacles[0]);  // overlapping
  EXPECT_THROW(BuildRoomMesh(room), InputError);
  room = PaperRoom();
  room.size.x() = -1;
  std::string why;
  EXPECT_FALSE(room.IsValid(&why));
  EXPECT_NE(why.find("size"), std::string::npos);
}

TEST(RoomBuilder, SeveralObstaclesStayWatertightWithEightWedgesEach) {
  BoxRoom room;
  room.size = Vec3(8, 6, 3);
  room.obstacles.push_back({Eigen::Vector2d(2, 2), Vec3(1, 1, 1), "wood"});
  room.obstacles.push_back({Eigen::Vector2d(2.5, 4.5), Vec3(2, 0.6, 1.8), "furniture"});
  room.obstacles.push_back({Eigen::Vector2d(6, 3), Vec3(0.05, 2, 2), "wood"});  // a thin screen
  for (const Mesh& mesh : {BuildRoomMesh(room), BuildReconstructedRoomMesh(room)}) {
    EXPECT_TRUE(BuildTopology(mesh).IsClosed());
  }
  // Every convex edge as one wedge: 8 per box, 8 for the 5 cm screen.
  WedgeOptions edges;
  edges.min_length_m = edges.min_face_depth_m = edges.bevel_max_m = 0;
  EXPECT_EQ(ExtractWedges(BuildRoomMesh(room), edges).size(), 24u);
  // By default the screen's two vertical ends and its top are knife edges on its midline (each a
  // pair of 90° edges 5 cm apart with the 5 cm end face between them), as a thin screen's are.
  WedgeOptions every;
  every.min_length_m = 0;
  const std::vector<Wedge> wedges = ExtractWedges(BuildRoomMesh(room), every);
  EXPECT_EQ(wedges.size(), 21u);
  int knives = 0;
  for (const Wedge& w : wedges)
    if (std::abs(w.n - 2.0) < 1e-6) {
      ++knives;
      EXPECT_NEAR(w.a.x(), 6.0, 1e-9);
      EXPECT_NEAR(w.b.x(), 6.0, 1e-9);
    }
  EXPECT_EQ(knives, 3);
  // The screen's two top edges across its thickness are shorter than the 0.1 m a wedge needs by
  // default (min_length_m).
  EXPECT_EQ(ExtractWedges(BuildRoomMesh(room)).size(), 19u);
}

TEST(RoomBuilder, FloorPlansMakeCornerAndDoorwayWedges) {
  // The L corridor's inner corner is its one convex edge; a doorway through a wall has four.
  const std::vector<std::pair<std::string, std::size_t>> expected = {
      {"l-corridor", 1}, {"two-rooms", 4}, {"cluttered", 32}};
  for (const auto& [name, wedges] : expected) {
    SCOPED_TRACE(name);
    const BoxRoom room = *BuiltinRoom(name);
    const Mesh mesh = BuildRoomMesh(room);
    EXPECT_TRUE(BuildTopology(mesh).IsClosed());
    EXPECT_EQ(ExtractWedges(mesh).size(), wedges);
    EXPECT_TRUE(BuildTopology(BuildReconstructedRoomMesh(room)).IsClosed());
  }
  // A zero-thickness screen: one two-sided rectangle whose sides and top are knife edges (n = 2);
  // its bottom edge meets the floor (non-manifold, not a wedge).
  const Mesh screen = BuildRoomMesh(*BuiltinRoom("paper-screen"));
  const auto knives = ExtractWedges(screen);
  ASSERT_EQ(knives.size(), 3u);
  for (const Wedge& w : knives) {
    EXPECT_NEAR(w.n, 2.0, 1e-12);
    EXPECT_NEAR(w.theta_w, 0.0, 1e-12);
    EXPECT_NEAR(w.Bisector().dot(w.n1), 0.0, 1e-12);  // points past the edge, off the screen
  }
  EXPECT_EQ(BuildTopology(screen).num_boundary_edges, 0u);
  EXPECT_GT(BuildTopology(screen).num_non_manifold_edges, 0u);
  const BoxRoom l = *BuiltinRoom("l-corridor");
  const auto corner = ExtractWedges(BuildRoomMesh(l))[0];
  EXPECT_NEAR(corner.a.x(), 6.0, 1e-12);
  EXPECT_NEAR(corner.a.y(), 2.0, 1e-12);
  EXPECT_NEAR(corner.Length(), 3.0, 1e-12);
  EXPECT_TRUE(l.InAir(Vec3(1, 1, 1)));
  EXPECT_FALSE(l.InAir(Vec3(1, 5, 1)));
}

TEST(RoomBuilder, DefaultReconstructionOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(ReconstructionOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
