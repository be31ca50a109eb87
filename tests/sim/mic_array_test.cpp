// The microphone array (sim/mic_array.cpp): the cube's corners, its aperture, and what an array
// must be.
#include "sim/mic_array.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace diffloc {
namespace {

TEST(MicArray, CubeCornersAreCentredWithTheDiagonalAsAperture) {
  const MicArray cube = MicArray::Cube(0.3);
  ASSERT_EQ(cube.size(), 8);
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : cube.positions) {
    sum += p;
    EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 0.15, 1e-12);
    EXPECT_NEAR(p.cwiseAbs().minCoeff(), 0.15, 1e-12);
  }
  EXPECT_LT(sum.norm(), 1e-12);
  EXPECT_NEAR(cube.Aperture(), 0.3 * std::sqrt(3.0), 1e-12);
  std::string why;
  EXPECT_TRUE(cube.IsValid(&why)) << why;
}

TEST(MicArray, TooFewCloseOrNonFiniteMicrophonesAreInvalid) {
  std::string why;
  const MicArray one{{Vec3::Zero()}};
  EXPECT_FALSE(one.IsValid(&why));
  const MicArray close{{Vec3::Zero(), Vec3(0.005, 0, 0)}};
  EXPECT_FALSE(close.IsValid(&why));
  EXPECT_EQ(why, "microphones[0] and [1] are closer than 1 cm");
  const MicArray nan{{Vec3::Zero(), Vec3(NAN, 0, 0)}};
  EXPECT_FALSE(nan.IsValid(&why));
  EXPECT_EQ(why, "microphones[1]: must be finite");
  const MicArray pair{{Vec3::Zero(), Vec3(0.02, 0, 0)}};
  EXPECT_TRUE(pair.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
