// One 64-bit seed drives a whole run: every bit of it counts, its streams are independent, and
// the same seed gives the same draw.
#include "core/seed.h"

#include <gtest/gtest.h>

#include <set>

#include "bench/eval/experiment.h"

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

TEST(Seed, SameSeedSameRunOtherSeedOtherDraw) {
  Scenario s = LoadScenario("static-clap-nlos");
  s.duration_s = 5;
  const PreparedScenario p = PrepareScenario(s);
  const std::vector<Method> methods{MakeMethod("diffloc", {}, 5)};
  const ExperimentResult a = RunSeed(p, 11, methods), b = RunSeed(p, 11, methods);
  const ExperimentResult c = RunSeed(p, 11 + (1ULL << 32), methods);
  ASSERT_EQ(a.runs[0].estimates.size(), b.runs[0].estimates.size());
  for (std::size_t i = 0; i < a.runs[0].estimates.size(); ++i)
    EXPECT_EQ(a.runs[0].estimates[i].position, b.runs[0].estimates[i].position);
  // A seed that differs only above bit 32 moves the claps (their ±30 ms jitter).
  auto onsets = [](const ExperimentResult& r) {
    std::vector<double> t;
    for (std::size_t h = 1; h < r.simulation.truth.size(); ++h)
      if (r.simulation.truth[h].active && !r.simulation.truth[h - 1].active)
        t.push_back(r.simulation.truth[h].t);
    return t;
  };
  EXPECT_EQ(onsets(a), onsets(b));
  EXPECT_NE(onsets(a), onsets(c));
}

}  // namespace
}  // namespace diffloc
