// Range checks of options (core/option_check.h): each passes what it says, fails NaN and ±∞, and
// its message names the key as written and the value.
#include "core/option_check.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace diffloc {
namespace {

TEST(OptionCheck, EachCheckPassesItsRangeAndNamesKeyAndValueOtherwise) {
  std::string why;
  const OptionCheck check(&why);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(check.InRange("a", 0, 0, 1));
  EXPECT_TRUE(check.InRange("a", 1, 0, 1));
  EXPECT_FALSE(check.InRange("a", 0, 0, 1, true));
  EXPECT_EQ(why, "a = 0: must be in (0, 1]");
  EXPECT_FALSE(check.InRange("theta_merge_deg", 90, 0, 90, false, true));
  EXPECT_EQ(why, "theta_merge_deg = 90: must be in [0, 90)");
  EXPECT_FALSE(check.InRange("a", nan, -inf, inf));
  EXPECT_TRUE(check.Finite("b", -1e300));
  EXPECT_FALSE(check.Finite("b", inf));
  EXPECT_EQ(why, "b = inf: must be a finite number");
  EXPECT_TRUE(check.Positive("c", 1e-12));
  EXPECT_FALSE(check.Positive("c", 0));
  EXPECT_EQ(why, "c = 0: must be positive");
  EXPECT_FALSE(check.Positive("c", nan));
  EXPECT_TRUE(check.NonNegative("d", 0));
  EXPECT_FALSE(check.NonNegative("d", -0.5));
  EXPECT_EQ(why, "d = -0.5: must be non-negative");
  EXPECT_TRUE(check.AtLeast("e", 2, 2));
  EXPECT_FALSE(check.AtLeast("e", 1, 2));
  EXPECT_EQ(why, "e = 1: must be at least 2");
  EXPECT_TRUE(check.PowerOfTwo("frame", 512, 64, 8192));
  EXPECT_FALSE(check.PowerOfTwo("frame", 500, 64, 8192));
  EXPECT_EQ(why, "frame = 500: must be a power of two in [64, 8192]");
  EXPECT_FALSE(check.PowerOfTwo("frame", 32, 64, 8192));
  EXPECT_FALSE(check.That(false, "taps", 7, "must be even"));
  EXPECT_EQ(why, "taps = 7: must be even");
  EXPECT_TRUE(check.Band(0, 8000));
  EXPECT_FALSE(check.Band(-1, 8000));
  EXPECT_EQ(why, "min_frequency_hz = -1: must be non-negative");
  EXPECT_FALSE(check.Band(300, 300));
  EXPECT_EQ(why, "max_frequency_hz = 300: must exceed min_frequency_hz");
  EXPECT_TRUE(OptionCheck(nullptr).InRange("a", 0.5, 0, 1));  // no message wanted
  EXPECT_FALSE(OptionCheck(nullptr).InRange("a", 2, 0, 1));
}

}  // namespace
}  // namespace diffloc
