// The radix-select median gives what std::nth_element gives, on floats of every sign and size.
#include "core/float_median.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace diffloc {
namespace {

double NthElementMedian(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(FloatMedian, AgreesWithNthElementOnSignsDuplicatesAndEveryLength) {
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0f, 3.0f);
  std::uniform_int_distribution<int> small(-3, 3);
  for (int n : {1, 2, 3, 4, 5, 16, 255, 256, 257, 2562}) {
    std::vector<double> wide(n), ties(n), tiny(n);
    for (int i = 0; i < n; ++i) {
      wide[i] = normal(rng);
      ties[i] = static_cast<float>(small(rng)) * 0.25f;  // many equal values, zeros, negatives
      tiny[i] = normal(rng) * 1e-30f;                    // subnormal-adjacent magnitudes
    }
    for (const auto* values : {&wide, &ties, &tiny})
      EXPECT_EQ(MedianOfFloats(*values), NthElementMedian(*values)) << "n " << n;
  }
}

TEST(FloatMedian, NegativeAndPositiveZeroAreOneMedian) {
  EXPECT_EQ(MedianOfFloats({-0.0, 0.0, -0.0}), 0.0);
  EXPECT_EQ(MedianOfFloats({-2.0, -1.0, -0.5}), -1.0);
  EXPECT_THROW(MedianOfFloats({}), std::invalid_argument);
}

}  // namespace
}  // namespace diffloc
