// The SRP-PHAT search grid: icosahedral level 4 has 2562 evenly spread directions.
#include "sim/sphere_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::AngleDeg;

TEST(SphereGrid, IcosahedralLevelFourHas2562EvenlySpreadDirections) {
  const SphereGrid g = SphereGrid::Icosahedral(4);
  ASSERT_EQ(g.directions.size(), 2562u);
  int fives = 0;
  double worst_gap = 0;
  for (std::size_t i = 0; i < g.directions.size(); ++i) {
    EXPECT_NEAR(g.directions[i].norm(), 1.0, 1e-12);
    ASSERT_TRUE(g.neighbours[i].size() == 5 || g.neighbours[i].size() == 6);
    fives += g.neighbours[i].size() == 5;
    for (int j : g.neighbours[i])
      worst_gap = std::max(worst_gap, AngleDeg(g.directions[i], g.directions[j]));
  }
  EXPECT_EQ(fives, 12);  // the icosahedron's own vertices
  EXPECT_LT(worst_gap, 5.0);
  EXPECT_GT(worst_gap, 3.0);
}

}  // namespace
}  // namespace diffloc
