// Accuracy gates: fixed-seed scenarios end to end (simulate → ODAS text → localize → score), with
// error bounds that a regression in the simulator, the tracer or the filter would break. The
// bounds leave room above what results/paper_suite.md reports; they are not the results.
#include <gtest/gtest.h>

#include "bench/experiment.h"

namespace diffloc {
namespace {

struct Gate {
  const char* scenario;
  double max_error_ra, max_error_da;
  double min_fraction;
};

TEST(AccuracyGate, PaperStaticScenarios) {
  for (const Gate& g :
       {Gate{"static-clap-nlos", 0.6, 0.6, 0.6}, Gate{"static-speech-nlos", 1.2, 1.2, 0.6},
        Gate{"cluttered-clap", 1.2, 1.2, 0.6}}) {
    SCOPED_TRACE(g.scenario);
    const ExperimentResult r = RunExperiment(LoadScenario(g.scenario), {0, 5}, {});
    ASSERT_EQ(r.runs.size(), 2u);
    EXPECT_LT(r.runs[0].score.mean_l2_m, g.max_error_ra);
    EXPECT_LT(r.runs[1].score.mean_l2_m, g.max_error_da);
    EXPECT_GT(r.runs[0].score.fraction_estimated, g.min_fraction);
    EXPECT_GT(r.runs[1].score.fraction_estimated, g.min_fraction);
    EXPECT_EQ(r.runs[0].mean_diffraction, 0.0);  // RA-SSL traces no diffraction ray
    EXPECT_GT(r.runs[1].mean_diffraction, 5.0);
    // Every active window of these scenarios is out of line of sight.
    EXPECT_EQ(r.runs[1].score.nlos_windows, r.runs[1].score.active_windows);
  }
}

// The signal-level front end (audio + SRP-PHAT), first 15 s of each scenario. RA-SSL must keep
// reporting and stay within its bound. Out of line of sight DA-SSL gets one ceiling ray per
// window and reports rarely (README); only its diffraction rays are checked there.
TEST(AccuracyGate, SignalLevelFrontEnd) {
  for (const Gate& g :
       {Gate{"static-clap-nlos-srp", 1.2, 0, 0.6}, Gate{"static-clap-los-srp", 1.8, 1.8, 0.35}}) {
    SCOPED_TRACE(g.scenario);
    Scenario s = LoadScenario(g.scenario);
    s.duration_s = 15;
    const ExperimentResult r = RunExperiment(s, {0, 5}, {});
    EXPECT_LT(r.runs[0].score.mean_l2_m, g.max_error_ra);
    EXPECT_GT(r.runs[0].score.fraction_estimated, g.min_fraction);
    if (g.max_error_da > 0) {
      EXPECT_LT(r.runs[1].score.mean_l2_m, g.max_error_da);
    } else {
      EXPECT_GT(r.runs[1].mean_diffraction, 1.0);  // the ceiling ray passes the box's top edges
    }
    // SRP-PHAT's peaks above the reader's 0.3 are about one arrival per window.
    EXPECT_LT(r.runs[1].mean_direct, 2.0);
    EXPECT_GE(r.runs[1].mean_direct, 1.0);
  }
}

TEST(AccuracyGate, SameSeedSameEstimates) {
  Scenario s = LoadScenario("static-clap-nlos");
  s.duration_s = 6;
  const ExperimentResult a = RunExperiment(s, {5}, {});
  const ExperimentResult b = RunExperiment(s, {5}, {});
  ASSERT_EQ(a.runs[0].estimates.size(), b.runs[0].estimates.size());
  for (std::size_t i = 0; i < a.runs[0].estimates.size(); ++i)
    EXPECT_EQ(a.runs[0].estimates[i].position, b.runs[0].estimates[i].position);
}

}  // namespace
}  // namespace diffloc
