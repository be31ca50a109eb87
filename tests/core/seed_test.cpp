// One 64-bit seed drives a whole run: every bit of it counts and its streams are independent.
#include "core/seed.h"

#include <gtest/gtest.h>

#include <set>

namespace diffloc {
namespace {

TEST(Seed, EveryBitCountsAndStreamsDiffer) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed : {1ULL, 2ULL, 1ULL + (1ULL << 32), 1ULL + (1ULL << 63)})
    for (SeedStream s : {SeedStream::kActivity, SeedStream::kWaveform, SeedStream::kDiffuseTail,
                         SeedStream::kSensorNoise, SeedStream::kFrontEnd, SeedStream::kFilter})
      EXPECT_TRUE(seen.insert(DeriveSeed(seed, s)).second);  // 24 distinct values
  EXPECT_NE(DeriveSeed(5, SeedStream::kDiffuseTail, 0), DeriveSeed(5, SeedStream::kDiffuseTail, 1));
  // The finaliser is SplitMix64's: its first output for state 0 is a known constant.
  EXPECT_EQ(MixSeed(0), 0xe220a8397b1dcdafULL);
}

}  // namespace
}  // namespace diffloc
