// DrawVec3 draws z, then y, then x, whatever the compiler (GCC's order for Vec3(d(rng), …), in
// which every earlier result was drawn), so one seed gives one answer under GCC and clang.
#include "core/random_vec3.h"

#include <gtest/gtest.h>

#include <random>

namespace diffloc {
namespace {

TEST(DrawVec3, DrawsZThenYThenX) {
  std::mt19937_64 rng(7), copy(7);
  std::normal_distribution<double> gauss(0.0, 1.0), same(0.0, 1.0);
  const Vec3 v = DrawVec3(gauss, rng);
  const double first = same(copy), second = same(copy), third = same(copy);
  EXPECT_EQ(v.z(), first);
  EXPECT_EQ(v.y(), second);
  EXPECT_EQ(v.x(), third);
  // The generator has moved on by exactly the three draws.
  EXPECT_EQ(rng(), copy());
}

}  // namespace
}  // namespace diffloc
