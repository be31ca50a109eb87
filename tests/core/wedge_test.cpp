#include "core/wedge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The eight wedges of the paper room's obstacle: x in {2.7, 4.3}, y in {3.1, 3.9}, top z = 2.
std::vector<std::pair<Vec3, Vec3>> PaperObstacleEdges() {
  const double x0 = 2.7, x1 = 4.3, y0 = 3.1, y1 = 3.9, h = 2.0;
  return {{{x0, y0, 0}, {x0, y0, h}}, {{x1, y0, 0}, {x1, y0, h}}, {{x0, y1, 0}, {x0, y1, h}},
          {{x1, y1, 0}, {x1, y1, h}}, {{x0, y0, h}, {x1, y0, h}}, {{x0, y1, h}, {x1, y1, h}},
          {{x0, y0, h}, {x0, y1, h}}, {{x1, y0, h}, {x1, y1, h}}};
}

// Every wedge matches one expected edge (either direction) within the tolerances, one-to-one.
void ExpectWedgesMatch(const std::vector<Wedge>& wedges, double position_tol, double angle_tol_deg,
                       double theta_w_tol_deg) {
  const auto expected = PaperObstacleEdges();
  ASSERT_EQ(wedges.size(), expected.size());
  std::vector<char> matched(expected.size(), 0);
  for (const Wedge& w : wedges) {
    bool found = false;
    for (std::size_t i = 0; i < expected.size() && !found; ++i) {
      const auto& [p, q] = expected[i];
      const bool forward = (w.a - p).norm() < position_tol && (w.b - q).norm() < position_tol;
      const bool backward = (w.a - q).norm() < position_tol && (w.b - p).norm() < position_tol;
      const double angle = std::acos(std::min(1.0, std::abs(w.e_z.dot((q - p).normalized()))));
      if ((forward || backward) && angle < angle_tol_deg * kDeg && !matched[i]) {
        matched[i] = 1;
        found = true;
      }
    }
    EXPECT_TRUE(found) << "unexpected wedge " << w.a.transpose() << " -> " << w.b.transpose();
    EXPECT_NEAR(w.theta_w, 90 * kDeg, theta_w_tol_deg * kDeg);
    EXPECT_NEAR(w.n, 1.5, theta_w_tol_deg / 180.0);
  }
}

// InAir without trigonometry is its definition by azimuth: p is in the air unless φ lies in
// (nπ + δ, 2π − δ), δ = 1e-9 + asin(slack / r), for obtuse, right, acute and knife wedges; points
// on a face or within the slack of the edge are in the air.
TEST(Wedges, InAirIsTheAzimuthDefinition) {
  constexpr double kPi = std::numbers::pi;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int solid = 0, air = 0;
  for (double n : {1.2, 1.5, 1.9, 2.0}) {
    Wedge w;
    w.a = Vec3(0.3, -0.2, 0.1);
    w.b = w.a + 2.0 * w.e_z;
    w.n = n;
    w.t2 = std::cos(n * kPi) * w.t1 + std::sin(n * kPi) * w.n1;
    w.n2 = std::cos(n * kPi - kPi / 2) * w.t1 + std::sin(n * kPi - kPi / 2) * w.n1;
    for (int i = 0; i < 20000; ++i) {
      const Vec3 p = w.a + Vec3(u(rng), u(rng), 1.0 + 1.5 * u(rng));
      for (double slack : {0.0, 0.03}) {
        const double r = (p - w.ClosestPoint(p)).norm();
        const double delta = 1e-9 + (slack > 0 ? std::asin(std::min(1.0, slack / r)) : 0.0);
        const double phi = w.Azimuth(p);
        // Away from the boundaries by more than rounding.
        if (std::abs(phi - n * kPi - delta) < 1e-9 || std::abs(2 * kPi - delta - phi) < 1e-9)
          continue;
        const bool want = r <= slack || phi <= n * kPi + delta || phi >= 2 * kPi - delta;
        EXPECT_EQ(w.InAir(p, slack), want) << n << " " << phi << " " << slack;
        ++(want ? air : solid);
      }
    }
    for (double d : {0.1, 0.7})  // on face 1 and on face 2
      for (const Vec3& face : {w.t1, w.t2}) EXPECT_TRUE(w.InAir(w.a + w.e_z + d * face, 0.0)) << n;
  }
  EXPECT_GT(solid, 1000);
  EXPECT_GT(air, 1000);
}

TEST(Wedges, PaperRoomHasExactlyTheObstaclesEightEdges) {
  const std::vector<Wedge> wedges = ExtractWedges(BuildRoomMesh(PaperRoom()));
  ExpectWedgesMatch(wedges, 1e-9, 1e-6, 1e-6);
  int vertical = 0, long_top = 0, short_top = 0;
  for (const Wedge& w : wedges) {
    if (std::abs(w.Length() - 2.0) < 1e-9) ++vertical;
    if (std::abs(w.Length() - 1.6) < 1e-9) ++long_top;
    if (std::abs(w.Length() - 0.8) < 1e-9) ++short_top;
  }
  EXPECT_EQ(vertical, 4);
  EXPECT_EQ(long_top, 2);
  EXPECT_EQ(short_top, 2);
}

TEST(Wedges, FrameIsRightHandedAndAzimuthSpansTheAir) {
  for (const Wedge& w : ExtractWedges(BuildRoomMesh(PaperRoom()))) {
    EXPECT_TRUE(w.t1.cross(w.n1).isApprox(w.e_z, 1e-9));
    EXPECT_NEAR(w.t1.dot(w.e_z), 0, 1e-12);
    EXPECT_NEAR(w.t2.dot(w.e_z), 0, 1e-12);
    EXPECT_NEAR(w.Azimuth(w.a + w.t1), 0.0, 1e-9);
    EXPECT_NEAR(w.Azimuth(w.a + w.t2), w.n * kPi, 1e-9);
    // The faces' interiors are where t1 and t2 point: a point just inside each face sits on the
    // obstacle's surface, and a point along n1 + n2 is in the air (φ inside (0, nπ)).
    const double phi_air = w.Azimuth(w.a + w.n1 + w.n2);
    EXPECT_GT(phi_air, 0.0);
    EXPECT_LT(phi_air, w.n * kPi);
  }
}

TEST(Wedges, ReconstructedPaperRoomGivesTheSameEightWedges) {
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    ReconstructionOptions options;
    options.seed = seed;
    const std::vector<Wedge> wedges =
        ExtractWedges(BuildReconstructedRoomMesh(PaperRoom(), options));
    // Issue 2: endpoints within 3 cm, directions within 2°. θ_w comes from the jittered faces'
    // normals next to the edge (each off by ~4° rms on a 0.25 m grid), so it gets 5°.
    ExpectWedgesMatch(wedges, 0.03, 2.0, 5.0);
    for (const Wedge& w : wedges) EXPECT_GE(w.num_pieces, 3);  // merged from grid pieces
  }
}

TEST(Wedges, ConcaveRoomCornersAreNotWedges) {
  BoxRoom empty;
  empty.size = Vec3(6, 5, 3);
  EXPECT_TRUE(ExtractWedges(BuildRoomMesh(empty)).empty());
}

TEST(Wedges, ThresholdAboveTheEdgeAngleRejectsEverything) {
  WedgeOptions options;
  options.theta_W_deg = 95;  // the box's normals differ by exactly 90°
  EXPECT_TRUE(ExtractWedges(BuildRoomMesh(PaperRoom()), options).empty());
  options.theta_W_deg = 85;
  EXPECT_EQ(ExtractWedges(BuildRoomMesh(PaperRoom()), options).size(), 8u);
}

// A single ridge of two rectangles meeting along the z axis with solid angle θ between them:
// one wedge with θ_w = θ and n = 2 − θ/π.
Mesh Ridge(double theta) {
  Mesh mesh;
  const Vec3 u1(1, 0, 0), u2(std::cos(theta), std::sin(theta), 0);
  mesh.vertices = {{0, 0, 0}, {0, 0, 1}, u1, u1 + Vec3(0, 0, 1), u2, u2 + Vec3(0, 0, 1)};
  // Normals point away from the solid between the two faces.
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}};
  CleanMesh(&mesh);
  return mesh;
}

TEST(Wedges, RidgeAngleGivesThetaWAndN) {
  for (double deg : {30.0, 60.0, 90.0, 120.0}) {
    SCOPED_TRACE(deg);
    const Mesh ridge = Ridge(deg * kDeg);
    // The normals point away from the solid wedge between the faces.
    EXPECT_LT(ridge.normals[0].y(), 0);
    const auto wedges = ExtractWedges(ridge);
    ASSERT_EQ(wedges.size(), 1u);
    EXPECT_NEAR(wedges[0].theta_w, deg * kDeg, 1e-9);
    EXPECT_NEAR(wedges[0].n, 2.0 - deg / 180.0, 1e-9);
    EXPECT_NEAR(wedges[0].Length(), 1.0, 1e-9);
  }
  // Turned inside out, the same ridge is concave: no wedge.
  Mesh inverted = Ridge(60 * kDeg);
  for (std::size_t t = 0; t < inverted.NumTriangles(); ++t) inverted.Flip(t);
  EXPECT_TRUE(ExtractWedges(inverted).empty());
}

// A 90° ridge along z whose edge is cut off by a bevel strip of width w·√2 (from (w, 0) to
// (0, w)), as a scan's plane simplification leaves edges: faces −y, the strip (−1, −1)/√2, −x.
Mesh BevelledRidge(double w) {
  Mesh mesh;
  mesh.vertices = {{1, 0, 0}, {1, 0, 1}, {w, 0, 0}, {w, 0, 1},
                   {0, w, 0}, {0, w, 1}, {0, 1, 0}, {0, 1, 1}};
  mesh.triangles = {{2, 0, 1}, {2, 1, 3}, {2, 3, 5}, {2, 5, 4}, {4, 5, 7}, {4, 7, 6}};
  CleanMesh(&mesh);
  return mesh;
}

// A 2 cm bevel is one 90° edge between the outer faces, on the strip's midline; with the
// collapse off it is two 135° edges; a bevel 14 cm wide stays two edges.
TEST(Wedges, ANarrowBevelIsOneEdgeBetweenTheOuterFaces) {
  const std::vector<Wedge> one = ExtractWedges(BevelledRidge(0.02));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].theta_w, 90 * kDeg, 1e-9);
  EXPECT_NEAR(one[0].n, 1.5, 1e-9);
  EXPECT_NEAR(one[0].Length(), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(one[0].e_z.z()), 1.0, 1e-12);
  EXPECT_NEAR(one[0].a.x(), 0.01, 1e-9);
  EXPECT_NEAR(one[0].a.y(), 0.01, 1e-9);
  // The frame's faces are the outer ones: the air side spans the 270° outside the solid.
  EXPECT_NEAR(std::abs(one[0].n1.dot(Vec3(0, 1, 0))) + std::abs(one[0].n2.dot(Vec3(0, 1, 0))), 1.0,
              1e-9);
  WedgeOptions off;
  off.bevel_max_m = 0;
  off.min_face_depth_m = 0;
  const std::vector<Wedge> two = ExtractWedges(BevelledRidge(0.02), off);
  ASSERT_EQ(two.size(), 2u);
  for (const Wedge& w : two) EXPECT_NEAR(w.theta_w, 135 * kDeg, 1e-9);
  // Without the collapse but with the face-depth check the 2.8 cm strip is too shallow a face
  // for either edge.
  off.min_face_depth_m = WedgeOptions{}.min_face_depth_m;
  EXPECT_TRUE(ExtractWedges(BevelledRidge(0.02), off).empty());
  EXPECT_EQ(ExtractWedges(BevelledRidge(0.1)).size(), 2u);  // a 14 cm strip is a face
}

// Two boxes end to end with a 4 cm gap: their top edges along x are one line broken across the
// triangulation (no shared vertex) and join into one 2.04 m wedge each side; the vertical edges
// facing each other across the gap are parallel and 4 cm apart but their faces look opposite
// ways, so they stay apart. With the join off, or a gap wider than merge_gap_m, all 16 remain.
TEST(Wedges, CollinearEdgesJoinAcrossASmallGap) {
  auto room_with_gap = [](double gap) {
    BoxRoom room = PaperRoom();
    room.obstacles = {{{2.0, 3.5}, {1.0, 0.8, 1.0}, "furniture"},
                      {{3.0 + gap, 3.5}, {1.0, 0.8, 1.0}, "furniture"}};
    return BuildRoomMesh(room);
  };
  const std::vector<Wedge> joined = ExtractWedges(room_with_gap(0.04));
  ASSERT_EQ(joined.size(), 14u);
  int long_top = 0;
  for (const Wedge& w : joined)
    if (std::abs(w.Length() - 2.04) < 1e-9) {
      ++long_top;
      EXPECT_NEAR(std::abs(w.e_z.x()), 1.0, 1e-12);
      EXPECT_NEAR(w.a.z(), 1.0, 1e-12);
      EXPECT_NEAR(w.n, 1.5, 1e-12);
    }
  EXPECT_EQ(long_top, 2);
  WedgeOptions off;
  off.merge_gap_m = 0;
  EXPECT_EQ(ExtractWedges(room_with_gap(0.04), off).size(), 16u);
  EXPECT_EQ(ExtractWedges(room_with_gap(0.3)).size(), 16u);
}

// A 90° edge along z: the first face 1 m deep, the second `depth` deep and cut into `strips`
// equal strips along the edge.
Mesh Step(double depth, int strips = 1) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0, 1}};
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}};
  for (int k = 1; k <= strips; ++k) {
    const int v = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back({0, depth * k / strips, 0});
    mesh.vertices.push_back({0, depth * k / strips, 1});
    const int p0 = k == 1 ? 0 : v - 2, p1 = k == 1 ? 1 : v - 1;  // the previous strip's far side
    mesh.triangles.push_back({p0, p1, v + 1});
    mesh.triangles.push_back({p0, v + 1, v});
  }
  CleanMesh(&mesh);
  return mesh;
}

// A face shallower than min_face_depth_m (5 cm) makes no wedge; the depth is the planar
// region's, however finely it is triangulated.
TEST(Wedges, AShallowFaceIsNoWedge) {
  EXPECT_TRUE(ExtractWedges(Step(0.03)).empty());
  EXPECT_EQ(ExtractWedges(Step(0.07)).size(), 1u);
  WedgeOptions off;
  off.min_face_depth_m = 0;
  EXPECT_EQ(ExtractWedges(Step(0.03), off).size(), 1u);
  EXPECT_EQ(ExtractWedges(Step(0.07, 7)).size(), 1u);  // seven 1 cm strips: still 7 cm deep
  EXPECT_TRUE(ExtractWedges(Step(0.03, 3)).empty());
}

// A 3 cm board standing on edge: its top end (two 90° edges 3 cm apart) is one knife edge on
// the board's midline, θ_w = 0 and n = 2, like a thin screen's.
TEST(Wedges, AThinBoardsEndIsAKnifeEdge) {
  Mesh board;
  const double t = 0.03;
  board.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {1, 0, 1},   // side y = 0
                    {0, t, 0}, {1, t, 0}, {0, t, 1}, {1, t, 1}};  // side y = t
  // The two sides and the top end, normals out of the board (−y, +y, +z).
  board.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {2, 3, 7}, {2, 7, 6}};
  CleanMesh(&board);
  const std::vector<Wedge> wedges = ExtractWedges(board);
  ASSERT_EQ(wedges.size(), 1u);
  EXPECT_NEAR(wedges[0].theta_w, 0.0, 1e-9);
  EXPECT_NEAR(wedges[0].n, 2.0, 1e-9);
  EXPECT_NEAR(wedges[0].a.y(), t / 2, 1e-9);
  EXPECT_NEAR(wedges[0].a.z(), 1.0, 1e-9);
  EXPECT_NEAR(wedges[0].Length(), 1.0, 1e-9);
}

TEST(Wedges, InvalidOptionsThrow) {
  WedgeOptions options;
  options.theta_W_deg = -1;
  EXPECT_THROW(ExtractWedges(BuildRoomMesh(PaperRoom()), options), InputError);
}

TEST(Wedges, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(WedgeOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
