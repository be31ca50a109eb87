// Scoring (bench/eval/scoring.cpp, DESIGN §8) on a hand-made run whose counts and errors are
// known: active and NLOS windows, the nearest truth sample, windows without an estimate.
#include "bench/eval/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace diffloc {
namespace {

WindowEstimate Estimate(double t, bool converged, const Vec3& position = Vec3::Zero()) {
  WindowEstimate e;
  e.t = t;
  e.has_observations = true;
  e.converged = converged;
  e.position = position;
  return e;
}

TEST(Scoring, CountsActiveAndNlosWindowsAndAveragesTheErrors) {
  const Vec3 hidden(0, 0, 0), seen(1, 0, 0);
  // Windows of 0.2 s centred at 0.1, 0.3, 0.5, 0.7.
  const std::vector<TruthSample> truth = {
      {0.05, hidden, true, false}, {0.15, hidden, true, false},  // NLOS, estimated: error 5
      {0.25, seen, true, true},    {0.35, seen, false, true},    // LOS, estimated: error 1
      {0.45, seen, false, true},   {0.55, seen, false, true},    // silent: not scored
      {0.65, hidden, true, false}};                              // NLOS, no estimate
  const std::vector<WindowEstimate> estimates = {
      Estimate(0.1, true, Vec3(3, 4, 0)), Estimate(0.3, true, Vec3(1, 0, 1)),
      Estimate(0.5, true, Vec3(9, 9, 9)), Estimate(0.7, false)};
  const Score s = ScoreEstimates(estimates, truth, 0.2);
  EXPECT_EQ(s.windows, 4);
  EXPECT_EQ(s.active_windows, 3);
  EXPECT_EQ(s.estimated_windows, 2);
  EXPECT_EQ(s.nlos_windows, 2);
  EXPECT_EQ(s.nlos_estimated, 1);
  EXPECT_DOUBLE_EQ(s.mean_l2_m, 3.0);
  EXPECT_DOUBLE_EQ(s.mean_l2_nlos_m, 5.0);
  EXPECT_DOUBLE_EQ(s.fraction_estimated, 2.0 / 3.0);
  // No estimate at all: the errors are NaN, not 0.
  const Score none = ScoreEstimates({Estimate(0.7, false)}, truth, 0.2);
  EXPECT_TRUE(std::isnan(none.mean_l2_m));
  EXPECT_EQ(none.fraction_estimated, 0.0);
}

TEST(Scoring, ImprovementIsTheErrorRatioMinusOne) {
  EXPECT_DOUBLE_EQ(Improvement(2.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(Improvement(1.0, 1.0), 0.0);
  EXPECT_LT(Improvement(1.0, 2.0), 0.0);
}

}  // namespace
}  // namespace diffloc
