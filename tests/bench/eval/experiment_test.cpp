// One run of a scenario over seeds: the same seed gives the same run, another seed another draw.
#include "bench/eval/experiment.h"

#include <gtest/gtest.h>

#include "tests/test_util.h"

namespace diffloc {
namespace {

TEST(Experiment, SameSeedSameRunOtherSeedOtherDraw) {
  Scenario s = testing::ShortBuiltin("static-clap-nlos", 5);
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

// RA-SSL is the method without diffraction: its forward predictions do not bend either, while
// DA-SSL keeps the base's diffractions.
TEST(Experiment, RaSslPredictsWithoutDiffraction) {
  LocalizerOptions base;
  base.forward.max_diffractions = 1;
  const Method ra = MakeMethod("diffloc", base, 0), da = MakeMethod("diffloc", base, 5);
  EXPECT_EQ(ra.name, "RA-SSL");
  EXPECT_EQ(ra.options.forward.max_diffractions, 0);
  EXPECT_EQ(da.name, "DA-SSL");
  EXPECT_EQ(da.options.tracer.N_d, 5);
  EXPECT_EQ(da.options.forward.max_diffractions, 1);
}

}  // namespace
}  // namespace diffloc
