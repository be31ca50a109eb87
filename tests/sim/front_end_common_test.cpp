// What both front ends share (sim/front_end_common.cpp): the defaults are ODAS's and valid, and
// a bad value is named as a scenario's frontend map writes it.
#include "sim/front_end_common.h"

#include <gtest/gtest.h>

#include <string>

namespace diffloc {
namespace {

TEST(FrontEndCommon, DefaultsAreOdasAndValidAndMessagesNameTheKey) {
  const FrontEndCommon defaults;
  std::string why;
  EXPECT_TRUE(defaults.IsValid(&why)) << why;
  EXPECT_EQ(defaults.hop_s * 16000, 128);  // ODAS's hop at 16 kHz
  EXPECT_EQ(defaults.max_directions, 4);
  FrontEndCommon bad;
  bad.max_directions = 0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_EQ(why, "max_directions = 0: must be in [1, 32]");
  bad = FrontEndCommon{};
  bad.hop_s = -0.008;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_EQ(why, "hop_s = -0.008: must be positive");
}

}  // namespace
}  // namespace diffloc
