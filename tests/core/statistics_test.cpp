// The spread over seeds (bench/eval/statistics.cpp): Hyndman & Fan type-7 quantiles, as numpy
// and R compute them, over the finite values only.
#include "core/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace diffloc {
namespace {

TEST(Statistics, Type7QuantilesOfTheFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // numpy.percentile([4, 1, 3, 2], [25, 50, 75]) = 1.75, 2.5, 3.25.
  const Spread s = SpreadOf({4, nan, 1, 3, std::numeric_limits<double>::infinity(), 2});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q25, 1.75);
  EXPECT_DOUBLE_EQ(s.q75, 3.25);
  // Five values: the quantiles fall on order statistics.
  const Spread five = SpreadOf({10, 0, 30, 20, 40});
  EXPECT_DOUBLE_EQ(five.median, 20);
  EXPECT_DOUBLE_EQ(five.q25, 10);
  EXPECT_DOUBLE_EQ(five.q75, 30);
  const Spread none = SpreadOf({nan});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.median));
}

TEST(Statistics, FormatsMedianAndQuartilesOrADashForNone) {
  EXPECT_EQ(FormatSpread(SpreadOf({0.25, 0.33, 0.41})), "0.33 [0.29, 0.37]");
  EXPECT_EQ(FormatSpread(SpreadOf({1.0})), "1.00");
  EXPECT_EQ(FormatSpread(SpreadOf({})), "–");
  EXPECT_EQ(FormatSpread(SpreadOf({1, 2}), "%.1f"), "1.5 [1.2, 1.8]");
  EXPECT_EQ(FormatNumber(std::nan("")), "–");
  EXPECT_EQ(FormatNumber(3.14159, "%.3f"), "3.142");
}

}  // namespace
}  // namespace diffloc
