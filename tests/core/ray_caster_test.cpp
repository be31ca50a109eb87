#include "core/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/random_vec3.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

bool InAir(const BoxRoom& room, const Vec3& p) {
  if (!Box3(Vec3::Zero(), room.size).contains(p)) return false;
  for (const BoxObstacle& o : room.obstacles)
    if (o.Bounds().contains(p)) return false;
  return true;
}

TEST(RayCaster, ClosestHitKnownDistancesAndNormals) {
  const BoxRoom room = PaperRoom();
  const RayCaster caster(BuildRoomMesh(room));
  // From (1, 1, 1) towards -x: the wall x = 0 at 1 m, its normal into the air (+x).
  auto hit = caster.ClosestHit({Vec3(1, 1, 1), Vec3(-3, 0, 0)});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 1.0, 1e-5);
  EXPECT_TRUE(hit->point.isApprox(Vec3(0, 1, 1), 1e-5));
  EXPECT_TRUE(hit->normal.isApprox(Vec3(1, 0, 0), 1e-9));
  // Towards the obstacle's front face y = 3.1 from (3.5, 1.4, 0.6): 1.7 m, normal -y.
  hit = caster.ClosestHit({Vec3(3.5, 1.4, 0.6), Vec3(0, 1, 0)});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 1.7, 1e-5);
  EXPECT_TRUE(hit->normal.isApprox(Vec3(0, -1, 0), 1e-9));
  // t_max shorter than the hit: no hit.
  EXPECT_FALSE(caster.ClosestHit({Vec3(3.5, 1.4, 0.6), Vec3(0, 1, 0), 0.0, 1.6}));
  // Up to the ceiling.
  hit = caster.ClosestHit({Vec3(3.5, 1.4, 0.6), Vec3(0, 0, 1)});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2.4, 1e-5);
}

TEST(RayCaster, OcclusionBehindTheObstacle) {
  const RayCaster caster(BuildRoomMesh(PaperRoom()));
  const Vec3 array(3.5, 1.4, 0.6), source(3.5, 5.4, 1.2);
  EXPECT_TRUE(caster.Occluded(array, source));
  EXPECT_FALSE(caster.Occluded(array, Vec3(1.0, 5.4, 1.2)));
  EXPECT_FALSE(caster.Occluded(Vec3(3.5, 1.4, 2.5), Vec3(3.5, 5.4, 2.5)));  // over the top
  // Points on surfaces do not occlude themselves.
  EXPECT_FALSE(caster.Occluded(Vec3(0, 1, 1), Vec3(1, 1, 1)));
}

TEST(RayCaster, BatchedAgreesWithSingle) {
  const RayCaster caster(BuildReconstructedRoomMesh(PaperRoom()));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Ray> rays;
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 o(3.5 + 2.5 * u(rng), 1.0 + 0.5 * u(rng), 1.5 + u(rng));
    rays.push_back({o, DrawVec3(u, rng)});
    segments.push_back({o, Vec3(3.5 + 3 * u(rng), 3.5 + 3 * u(rng), 1.5 + 1.4 * u(rng))});
  }
  const auto hits = caster.ClosestHits(rays);
  const auto occluded = caster.OccludedBatch(segments);
  int num_occluded = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto single = caster.ClosestHit(rays[i]);
    ASSERT_EQ(single.has_value(), hits[i].has_value());
    if (single) {
      EXPECT_EQ(single->triangle, hits[i]->triangle);
      EXPECT_NEAR(single->distance, hits[i]->distance, 1e-6);
    }
    EXPECT_EQ(caster.Occluded(segments[i].first, segments[i].second), occluded[i]);
    num_occluded += occluded[i];
  }
  EXPECT_GT(num_occluded, 50);  // the obstacle does block some of them
  EXPECT_LT(num_occluded, 1950);
}

TEST(RayCaster, NonFiniteRaysNeitherCrashNorHit) {
  const RayCaster caster(BuildRoomMesh(PaperRoom()));
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  const Vec3 o(1, 1, 1);
  EXPECT_FALSE(caster.ClosestHit({Vec3(nan, 1, 1), Vec3(1, 0, 0)}));
  EXPECT_FALSE(caster.ClosestHit({o, Vec3(nan, 0, 0)}));
  EXPECT_FALSE(caster.ClosestHit({o, Vec3(inf, 0, 0)}));
  EXPECT_FALSE(caster.ClosestHit({o, Vec3(0, 0, 0)}));
  EXPECT_FALSE(caster.ClosestHit({o, Vec3(1, 0, 0), 0.0, nan}));
  const std::vector<Ray> rays{{Vec3(inf, 0, 0), Vec3(1, 0, 0)}, {o, Vec3(-1, 0, 0)}};
  const auto hits = caster.ClosestHits(rays);
  EXPECT_FALSE(hits[0]);
  EXPECT_TRUE(hits[1]);
}

// Watertightness: rays from random points in the air of the closed room never escape.
// Embree's own bar for its watertight mode is 2e-5; ours is 1e-5 over 10^6 rays.
void ExpectNoLeaks(const Mesh& mesh, const BoxRoom& room, std::uint64_t seed) {
  const RayCaster caster(mesh);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.05, room.size.x() - 0.05),
      uy(0.05, room.size.y() - 0.05), uz(0.05, room.size.z() - 0.05);
  std::normal_distribution<double> g;
  constexpr int kRays = 1'000'000, kBatch = 10'000;
  long misses = 0;
  std::vector<Ray> batch;
  for (int i = 0; i < kRays; i += kBatch) {
    batch.clear();
    while (static_cast<int>(batch.size()) < kBatch) {
      const Vec3 o(ux(rng), uy(rng), uz(rng));
      if (!InAir(room, o)) continue;
      // Inside an obstacle's 5 cm margin the box test above is not exact; keep well clear.
      bool near_obstacle = false;
      for (const BoxObstacle& ob : room.obstacles) {
        Box3 grown = ob.Bounds();
        grown.extend(grown.min() - Vec3::Constant(0.05)).extend(grown.max() + Vec3::Constant(0.05));
        near_obstacle |= grown.contains(o);
      }
      if (near_obstacle) continue;
      batch.push_back({o, DrawVec3(g, rng)});
    }
    for (const auto& hit : caster.ClosestHits(batch)) misses += !hit;
  }
  const double rate = static_cast<double>(misses) / kRays;
  EXPECT_LE(rate, 1e-5) << misses << " of " << kRays << " rays escaped";
}

TEST(RayCaster, ClosedPaperRoomDoesNotLeak) {
  ExpectNoLeaks(BuildRoomMesh(PaperRoom()), PaperRoom(), 11);
}

TEST(RayCaster, ReconstructedPaperRoomDoesNotLeak) {
  ExpectNoLeaks(BuildReconstructedRoomMesh(PaperRoom()), PaperRoom(), 12);
}

}  // namespace
}  // namespace diffloc
