// A source's track: it walks its waypoints at its speed.
#include "sim/track.h"

#include <gtest/gtest.h>

namespace diffloc {
namespace {

TEST(Track, WalksWaypointsAtItsSpeed) {
  Track t;
  t.waypoints = {Vec3(0, 0, 1), Vec3(3, 0, 1), Vec3(3, 4, 1)};
  t.speed_mps = 0.5;
  EXPECT_NEAR(t.Length(), 7.0, 1e-12);
  EXPECT_NEAR(t.Duration(), 14.0, 1e-12);
  EXPECT_TRUE(t.At(2.0).isApprox(Vec3(1, 0, 1)));
  EXPECT_TRUE(t.At(8.0).isApprox(Vec3(3, 1, 1)));
  EXPECT_TRUE(t.At(100.0).isApprox(Vec3(3, 4, 1)));
  EXPECT_TRUE(t.Heading(8.0).isApprox(Vec3(0, 1, 0)));
  std::string why;
  t.speed_mps = 0;
  EXPECT_FALSE(t.IsValid(&why));
}

}  // namespace
}  // namespace diffloc
