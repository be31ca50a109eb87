#include "core/backward_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/propagation_paths.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

constexpr double kPi = std::numbers::pi;

TracerOptions OneBounce() {
  TracerOptions o;
  o.max_order = 1;
  return o;
}

TEST(BackwardTracer, RayThroughAnEdgePointSpawnsExactlyNdConeRaysInTheShadow) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const BackwardTracer tracer(mesh, OneBounce());
  // From the left of the box, level with it, at the front-left vertical edge: every other edge
  // is more than acos(0.95) = 18° off this ray.
  const Vec3 q(1.0, 3.5, 1.0), m(2.7, 3.1, 1.0);
  const Vec3 d = (m - q).normalized();
  const auto hit = tracer.caster().ClosestHit({q, d});
  ASSERT_TRUE(hit);
  const auto hits = tracer.Diffractions(q, d, hit->distance, true, -1);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].v_d, 1.0, 1e-12);
  EXPECT_LT((hits[0].m_d - m).norm(), 1e-9);
  const Wedge& w = tracer.wedges()[hits[0].wedge];
  const auto cone = tracer.ConeDirections(w, q, hits[0].m_d);
  ASSERT_EQ(cone.size(), 5u);
  const double phi_q = w.Azimuth(q);
  // The shadow region seen from q: (φ_q + π, nπ) or (0, φ_q − π).
  const bool near_face1 = phi_q < (w.n - 1) * kPi;
  ASSERT_TRUE(near_face1 || phi_q > kPi);
  const double lo = near_face1 ? phi_q + kPi : 0.0, hi = near_face1 ? w.n * kPi : phi_q - kPi;
  for (const Vec3& c : cone) {
    EXPECT_NEAR(c.norm(), 1.0, 1e-12);
    EXPECT_NEAR(c.dot(w.e_z), d.dot(w.e_z), 1e-9);  // Keller's cone
    const double phi = w.Azimuth(hits[0].m_d + c);
    EXPECT_GT(phi, lo + 1e-9);  // strictly inside the shadow, none in the lit region
    EXPECT_LT(phi, hi - 1e-9);
  }
  // Through Trace: one primary ray, N_d diffraction rays (and at most one reflection).
  TraceCounts counts;
  tracer.Trace(q, {{d, 1.0}}, &counts);
  EXPECT_EQ(counts.direct, 1);
  EXPECT_EQ(counts.diffraction, 5);
}

// A ray along the box's front face (y = 3.1) that meets the face 0.6 m before the front-left
// edge (2.7, 3.1): DESIGN's rule refuses that edge ("behind the surface the ray hits"); with
// edge_reach_m it counts when the hit is within reach of it. The front-right edge, which the ray
// passes 6 cm from before the hit, diffracts either way.
TEST(BackwardTracer, EdgeReachLetsARayThatHitsTheFaceJustBeforeAnEdgeDiffract) {
  const Vec3 q(5.0, 3.0, 1.0), hit_point(3.3, 3.1, 1.0);
  const Vec3 d = (hit_point - q).normalized();
  for (const double reach : {0.0, 0.5, 1.0}) {
    SCOPED_TRACE(reach);
    TracerOptions o = OneBounce();
    o.edge_reach_m = reach;
    const BackwardTracer tracer(BuildRoomMesh(PaperRoom()), o);
    const auto hit = tracer.caster().ClosestHit({q, d});
    ASSERT_TRUE(hit);
    ASSERT_LT((hit->point - hit_point).norm(), 1e-4);  // float geometry
    int left = 0, right = 0;
    for (const DiffractionPoint& dp : tracer.Diffractions(q, d, hit->distance, true, -1)) {
      left += std::abs(dp.m_d.x() - 2.7) < 1e-6 && std::abs(dp.m_d.y() - 3.1) < 1e-6;
      right += std::abs(dp.m_d.x() - 4.3) < 1e-6 && std::abs(dp.m_d.y() - 3.1) < 1e-6;
    }
    EXPECT_EQ(right, 1);
    EXPECT_EQ(left, reach >= 0.6 ? 1 : 0);
    // Without a hit (the segment ends on its length budget) the reach does not apply.
    int left_no_hit = 0;
    for (const DiffractionPoint& dp : tracer.Diffractions(q, d, hit->distance, false, -1))
      left_no_hit += std::abs(dp.m_d.x() - 2.7) < 1e-6;
    EXPECT_EQ(left_no_hit, 0);
  }
}

TEST(BackwardTracer, RaysFarFromEdgesOrIntoRoomCornersSpawnNone) {
  const BackwardTracer tracer(BuildRoomMesh(PaperRoom()), OneBounce());
  const Vec3 q(1.0, 3.5, 1.0), m(2.7, 3.1, 1.0);
  const Vec3 d = (m - q).normalized();
  // Turned 30° about the vertical, away from the box: v_d = cos 30° < 0.95 for that edge, and no
  // other edge is near.
  const Vec3 off = Eigen::AngleAxisd(-30 * kPi / 180, Vec3::UnitZ()) * d;
  const auto hit = tracer.caster().ClosestHit({q, off});
  ASSERT_TRUE(hit);
  EXPECT_TRUE(tracer.Diffractions(q, off, hit->distance, true, -1).empty());
  // Towards the concave corner of the room at (0, 0, ·): no wedge there.
  TraceCounts counts;
  tracer.Trace(q, {{(Vec3(0, 0, 1.2) - q).normalized(), 1.0}}, &counts);
  EXPECT_EQ(counts.diffraction, 0);
  // N_d = 0 (RA-SSL) makes no diffraction ray at all.
  TracerOptions ra;
  ra.N_d = 0;
  const BackwardTracer ra_tracer(BuildRoomMesh(PaperRoom()), ra);
  ra_tracer.Trace(q, {{d, 1.0}}, &counts);
  EXPECT_EQ(counts.diffraction, 0);
}

TEST(BackwardTracer, MergesNearbyDirectionsStrongestFirst) {
  const BackwardTracer tracer(BuildRoomMesh(PaperRoom()), {});
  const Vec3 a = Vec3(1, 0, 0), b = Eigen::AngleAxisd(0.1, Vec3::UnitZ()) * a;  // 5.7° apart
  const Vec3 c = Vec3(0, 1, 0);
  const auto merged = tracer.MergeArrivals({{a, 0.5}, {c, 0.9}, {b, 0.5}});
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_NEAR(merged[0].energy, 1.0, 1e-12);  // a + b outweigh c
  EXPECT_TRUE(merged[0].direction.isApprox((a + b).normalized(), 1e-12));
  EXPECT_TRUE(merged[1].direction.isApprox(c, 1e-12));
  // Spreads (issue 24): the energy-weighted mean over the merged directions that report one; a
  // direction without one leaves the arrival without one.
  std::vector<WorldDirection> spread = {{a, 0.6}, {b, 0.2}, {c, 0.9}};
  spread[0].spread_deg = 4.0;
  spread[1].spread_deg = 12.0;
  const auto with = tracer.MergeArrivals(spread);
  ASSERT_EQ(with.size(), 2u);
  ASSERT_TRUE(with[1].spread_deg);
  EXPECT_NEAR(*with[1].spread_deg, (0.6 * 4 + 0.2 * 12) / 0.8, 1e-12);
  EXPECT_FALSE(with[0].spread_deg);
}

// Noise-free inversion: the simulator's exact arrival directions, traced back on the true mesh.
// A reflection path's tree passes within 1 mm of the source. For a diffraction path the cone
// rays sample the shadow interval at spacing Δφ = (φ_b − φ_a)/(N_d + 1), and the true azimuth is
// at most Δφ from a sample (Δφ/2 between samples, Δφ at the interval's ends), so some ray passes
// within ℓ · Δφ of the source, ℓ the unfolded distance from the last edge to the source.
TEST(BackwardTracer, NoiseFreeInversionReachesTheSource) {
  for (const std::string room : {"paper", "paper-screen"}) {
    SCOPED_TRACE(room);
    const Mesh mesh = BuildRoomMesh(*BuiltinRoom(room));
    const Vec3 S(3.5, 5.4, 1.2), R(3.5, 1.4, 0.6);
    const auto paths = PathFinder(mesh).Find(S, R);
    TracerOptions options;
    const BackwardTracer tracer(mesh, options);
    int reflections = 0, diffractions = 0;
    for (const PropagationPath& p : paths) {
      if (p.diffractions > 1) continue;  // two cones compound; the bound below is for one
      if (p.length_m > options.max_length_m) continue;  // beyond the tracer's length budget
      const auto trees = tracer.Trace(R, {{p.arrival_dir, 1.0}});
      ASSERT_EQ(trees.size(), 1u);
      double closest = 1e9;
      for (const RaySegment& s : trees[0].segments) {
        const Vec3 d = s.end - s.origin;
        const double a = std::clamp((S - s.origin).dot(d) / d.squaredNorm(), 0.0, 1.0);
        closest = std::min(closest, (S - s.origin - a * d).norm());
      }
      if (p.diffractions == 0) {
        EXPECT_LT(closest, 1e-3) << p.kind << " order " << p.order << " via "
                                 << p.points[1].transpose();
        ++reflections;
      } else {
        // The edge index along the path, and the unfolded length from it to the source.
        std::size_t k = 0;
        while (!p.is_diffraction[k]) ++k;
        const Vec3& q_edge = p.points[k + 1];
        double ell = 0;
        for (std::size_t i = 0; i <= k; ++i) ell += (p.points[i + 1] - p.points[i]).norm();
        const Wedge* w = nullptr;
        for (const Wedge& x : tracer.wedges())
          if ((x.ClosestPoint(q_edge) - q_edge).norm() < 1e-6) w = &x;
        ASSERT_NE(w, nullptr);
        // The tracer sends rays only into the shadow region seen from the receiver's side
        // (DESIGN §5.1); a path that leaves the edge into the lit region is not inverted.
        const double phi_q = w->Azimuth(p.points[k + 2]), phi_s = w->Azimuth(p.points[k]);
        double lo = 0, hi = 0;
        if (phi_q < (w->n - 1) * kPi) {
          lo = phi_q + kPi;
          hi = w->n * kPi;
        } else if (phi_q > kPi) {
          hi = phi_q - kPi;
        }
        if (!(phi_s > lo && phi_s < hi)) continue;
        const double spacing = (hi - lo) / (options.N_d + 1);
        EXPECT_LT(closest, ell * spacing + 1e-3) << p.kind << " ℓ = " << ell;
        ++diffractions;
      }
    }
    EXPECT_GE(reflections, 5);
    if (room == "paper-screen") {
      EXPECT_GE(diffractions, 3);
    }
  }
}

// The tracer accepts N_d ≤ 100, order ≤ 8 and 4 diffractions, about N_d⁴ rays per arrival. The
// window's cap stops it: no more rays than max_rays, the refused ones counted, every arrival
// still traced (the cap is shared out over the arrivals). That this finishes at all (billions of
// rays uncapped) is the check; its speed is not asserted here.
TEST(BackwardTracer, RayCapBoundsAnExtremeSetting) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  TracerOptions o;
  o.N_d = 100;
  o.max_order = 8;
  o.max_diffractions = 4;
  o.max_length_m = 60;
  o.max_rays = 20000;
  const BackwardTracer tracer(mesh, o);
  const Vec3 array(3.5, 1.4, 0.6);
  // Towards the box's top front edge and its side edges, and up to the ceiling over it.
  std::vector<WorldDirection> directions;
  for (const Vec3& target : {Vec3(3.5, 3.1, 2.0), Vec3(2.7, 3.1, 1.0), Vec3(4.3, 3.1, 1.5),
                             Vec3(6.0, 4.0, 2.5), Vec3(0.5, 2.0, 2.5)})
    directions.push_back({(target - array).normalized(), 1.0});
  TraceCounts counts;
  const auto trees = tracer.Trace(array, directions, &counts);
  const std::size_t arrivals = tracer.MergeArrivals(directions).size();
  EXPECT_GE(arrivals, 4u);
  EXPECT_EQ(trees.size(), arrivals);  // every arrival got its share
  EXPECT_LE(counts.total(), o.max_rays);
  EXPECT_GT(counts.total(), o.max_rays / 2);
  EXPECT_GT(counts.cut, 0);
  EXPECT_GT(counts.diffraction, 1000);
  std::size_t segments = 0;
  for (const RayPathTree& tree : trees) {
    EXPECT_LE(tree.segments.size(), static_cast<std::size_t>(o.max_rays));
    segments += tree.segments.size();
  }
  EXPECT_EQ(segments, static_cast<std::size_t>(counts.total()));
  // The default options never reach the cap on the same window.
  TraceCounts usual;
  BackwardTracer(mesh, TracerOptions{}).Trace(array, directions, &usual);
  EXPECT_EQ(usual.cut, 0);
  o.max_rays = 0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_rays"), std::string::npos);
}

TEST(BackwardTracer, DirectionsWithDelaysFarApartStayTwoArrivals) {
  const Mesh mesh = BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)});
  BackwardTracer tracer(mesh, TracerOptions{});
  const Vec3 u = Vec3(1, 0.2, 0).normalized(), v = Vec3(1, 0.25, 0).normalized();  // 2.7° apart
  std::vector<int> of;
  EXPECT_EQ(tracer.MergeArrivals({{u, 1.0}, {v, 0.9}}, &of).size(), 1u);
  EXPECT_EQ(of, (std::vector<int>{0, 0}));
  EXPECT_EQ(tracer.MergeArrivals({{u, 1.0, 0.0, 0}, {v, 0.9, 0.5, 0}}).size(), 1u);  // 0.5 ms
  EXPECT_EQ(tracer.MergeArrivals({{u, 1.0, 0.0, 0}, {v, 0.9, 3.0, 0}}, &of).size(), 2u);
  EXPECT_EQ(of, (std::vector<int>{0, 1}));
}

TEST(BackwardTracer, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(TracerOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
