// Scoring (bench/eval/scoring.cpp, DESIGN §8) on a hand-made run whose counts and errors are
// known: active and NLOS windows, the nearest truth sample, windows without an estimate.
#include "bench/eval/scoring.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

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

// DESIGN §8's cut-off error on known answers: silence scores exactly c, exact estimates 0, an
// estimate 5 m off counts c.
TEST(Scoring, CutoffErrorCountsSilenceAndFarEstimatesAsTheCutoff) {
  const Vec3 source(1, 2, 1);
  std::vector<TruthSample> truth;
  std::vector<WindowEstimate> silent, exact, mixed;
  for (int w = 0; w < 5; ++w) {
    const double t = 0.1 + 0.2 * w;
    truth.push_back({t, source, true, false});
    silent.push_back(Estimate(t, false));
    exact.push_back(Estimate(t, true, source));
  }
  // Windows: exact, 5 m off, 0.5 m off, silent, 1 m off → (0 + c + 0.5 + c + 1) / 5.
  mixed = exact;
  mixed[1].position = source + Vec3(3, 4, 0);
  mixed[2].position = source + Vec3(0, 0.5, 0);
  mixed[3].converged = false;
  mixed[4].position = source + Vec3(1, 0, 0);
  for (const double c : {2.0, 1.0, 7.5}) {
    const Score s = ScoreEstimates(silent, truth, 0.2, c);
    EXPECT_DOUBLE_EQ(s.cutoff_error_m, c);
    EXPECT_DOUBLE_EQ(s.cutoff_m, c);
    EXPECT_TRUE(std::isnan(s.mean_l2_m));  // the mean error has nothing to average
    EXPECT_DOUBLE_EQ(ScoreEstimates(exact, truth, 0.2, c).cutoff_error_m, 0.0);
    const double expected =
        (0.0 + std::min(5.0, c) + std::min(0.5, c) + c + std::min(1.0, c)) / 5.0;
    EXPECT_DOUBLE_EQ(ScoreEstimates(mixed, truth, 0.2, c).cutoff_error_m, expected) << c;
  }
  // The default c is DESIGN's 2 m, and the 5 m estimate counts 2, not 5.
  EXPECT_DOUBLE_EQ(kDefaultCutoffM, 2.0);
  EXPECT_DOUBLE_EQ(ScoreEstimates(mixed, truth, 0.2).cutoff_error_m, (0 + 2 + 0.5 + 2 + 1) / 5.0);
  // The mean error over the windows with an estimate ignores the silent one.
  EXPECT_DOUBLE_EQ(ScoreEstimates(mixed, truth, 0.2).mean_l2_m, (0 + 5 + 0.5 + 1) / 4.0);
}

TEST(Scoring, CutoffErrorSkipsSilentWindowsOfTheSourceAndIsNanWithoutAny) {
  const Vec3 source(0, 0, 0);
  // Window 0.3 has no active truth sample: neither its estimate nor its silence is scored.
  const std::vector<TruthSample> truth = {{0.1, source, true, false}, {0.3, source, false, false}};
  const std::vector<WindowEstimate> estimates = {Estimate(0.1, true, Vec3(0.4, 0, 0)),
                                                 Estimate(0.3, false)};
  EXPECT_DOUBLE_EQ(ScoreEstimates(estimates, truth, 0.2).cutoff_error_m, 0.4);
  const std::vector<TruthSample> quiet = {{0.1, source, false, false}};
  EXPECT_TRUE(std::isnan(ScoreEstimates(estimates, quiet, 0.2).cutoff_error_m));
}

TEST(Scoring, ACutoffMustBeAPositiveDistance) {
  EXPECT_NO_THROW(CheckCutoff(0.5));
  for (const double bad : {0.0, -1.0, double(NAN), double(INFINITY)}) {
    try {
      CheckCutoff(bad, "--cutoff-m");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--cutoff-m"), std::string::npos) << e.what();
    }
  }
}

TEST(Scoring, ImprovementIsTheErrorRatioMinusOne) {
  EXPECT_DOUBLE_EQ(Improvement(2.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(Improvement(1.0, 1.0), 0.0);
  EXPECT_LT(Improvement(1.0, 2.0), 0.0);
}

}  // namespace
}  // namespace diffloc

namespace diffloc {
namespace {

// Several sources (issue 28): each window's term is its OSPA of order 1 with cut-off c, and
// each source's error comes from the window's optimal assignment.
TEST(Scoring, SeveralSourcesScoreEachWindowByOspaAndEachSourceByItsAssignment) {
  const Vec3 a(0, 0, 0), b(3, 0, 0);
  // Windows of 0.2 s at 0.1 (both sound), 0.3 (only b), 0.5 (neither).
  std::vector<TruthSample> truth;
  for (double t : {0.05, 0.15, 0.25, 0.35, 0.45, 0.55}) {
    truth.push_back({t, a, t < 0.2, false, 0});
    truth.push_back({t, b, t < 0.4, true, 1});
  }
  // Window 1: one estimate 0.5 m from a: OSPA (0.5 + c) / 2; a gets 0.5, b gets c.
  // Window 2: one estimate 1 m from b: OSPA 1; b gets 1.
  // Window 3: silent, not scored even with an estimate.
  const std::vector<WindowEstimate> estimates = {Estimate(0.1, true, Vec3(0.5, 0, 0)),
                                                 Estimate(0.3, true, Vec3(3, 1, 0)),
                                                 Estimate(0.5, true, Vec3(9, 9, 9))};
  const Score s = ScoreEstimates(estimates, truth, 0.2, 2.0);
  EXPECT_EQ(s.windows, 3);
  EXPECT_EQ(s.active_windows, 2);
  EXPECT_EQ(s.estimated_windows, 2);
  EXPECT_DOUBLE_EQ(s.cutoff_error_m, ((0.5 + 2.0) / 2 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(s.mean_l2_m, (0.5 + 1.0) / 2);  // over the assigned pairs
  ASSERT_EQ(s.per_source.size(), 2u);
  EXPECT_EQ(s.per_source[0].active_windows, 1);
  EXPECT_EQ(s.per_source[0].assigned_windows, 1);
  EXPECT_DOUBLE_EQ(s.per_source[0].cutoff_error_m, 0.5);
  EXPECT_EQ(s.per_source[1].active_windows, 2);
  EXPECT_EQ(s.per_source[1].assigned_windows, 1);
  EXPECT_DOUBLE_EQ(s.per_source[1].cutoff_error_m, (2.0 + 1.0) / 2);
  // Two estimates in window 1, one on each source: OSPA 0 there.
  std::vector<WindowEstimate> both = estimates;
  both.insert(both.begin() + 1, Estimate(0.1, true, b));
  both[0].position = a;
  const Score two = ScoreEstimates(both, truth, 0.2, 2.0);
  EXPECT_EQ(two.windows, 3);
  EXPECT_DOUBLE_EQ(two.cutoff_error_m, (0.0 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(two.per_source[1].cutoff_error_m, (0.0 + 1.0) / 2);
  // Silence everywhere scores c, as for one source.
  const Score silent = ScoreEstimates({Estimate(0.1, false), Estimate(0.3, false)}, truth, 0.2);
  EXPECT_DOUBLE_EQ(silent.cutoff_error_m, 2.0);
}

// One source: per_source holds that source's cut-off error, the scenario's own.
TEST(Scoring, OneSourceHasOnePerSourceEntryEqualToTheCutoffError) {
  const std::vector<TruthSample> truth = {{0.05, Vec3(1, 0, 0), true, false},
                                          {0.25, Vec3(1, 0, 0), true, false}};
  const Score s =
      ScoreEstimates({Estimate(0.1, true, Vec3(1, 1, 0)), Estimate(0.3, false)}, truth, 0.2, 2.0);
  ASSERT_EQ(s.per_source.size(), 1u);
  EXPECT_DOUBLE_EQ(s.per_source[0].cutoff_error_m, s.cutoff_error_m);
  EXPECT_DOUBLE_EQ(s.cutoff_error_m, (1.0 + 2.0) / 2);
}

}  // namespace
}  // namespace diffloc
