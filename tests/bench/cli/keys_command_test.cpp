// `diffloc keys`: every key with its default and meaning, the front-end kinds from their table,
// and the resolved parameter file that `--params` reads back.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "core/localizer.h"
#include "scenarios/localizer_params.h"
#include "scenarios/scenario.h"
#include "tests/bench/cli/cli_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::CliResult;
using testing::RunDiffloc;

TEST(KeysCommand, ListsScenarioAndLocalizerKeysWithTheirDefaultsAndTheFrontEnds) {
  const CliResult r = RunDiffloc({"keys"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line : {"frontend.srp.frame = 512", "frontend.onset.rise_db = 10",
                           "source.activity.clap_burst_s = 0.06", "gcc-phat", "[audio]",
                           "likelihood = product [sum]", "sigma_axis = 2 [2]"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line;
}

TEST(KeysCommand, TheResolvedFileIsWhatParamsReadsAndABadPresetIsNamed) {
  const testing::TempDir dir;
  testing::WriteText(dir / "mine.yaml", "preset: paper\nN_p: 250\n");
  const CliResult r = RunDiffloc({"keys", "--resolved", "--params", (dir / "mine.yaml").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  LocalizerOptions o;
  OdasReadOptions odas;
  ParseLocalizerParams(r.out, "resolved.yaml", &o, &odas);
  EXPECT_EQ(o.filter.N_p, 250);
  EXPECT_EQ(o.filter.likelihood, Likelihood::kSum);  // the paper preset's, written out
  const CliResult bad = RunDiffloc({"keys", "--preset", "nope"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("one of paper, diffloc"), std::string::npos) << bad.err;
}

// `run --out` writes what ran beside the per-seed files: the resolved scenario and each method's
// parameter file, which read back to the scenario and to that method's options.
TEST(KeysCommand, RunWritesTheResolvedScenarioAndEachMethodsParameters) {
  const testing::TempDir dir;
  const CliResult r = RunDiffloc({"run", "static-clap-nlos", "--seeds", "1", "--preset", "paper",
                                  "--out", (dir / "run").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& [method, N_d] : {std::pair{"RA-SSL", 0}, std::pair{"DA-SSL", 5}}) {
    LocalizerOptions o;
    OdasReadOptions odas;
    LoadLocalizerParams(dir / "run" / ("params-" + std::string(method) + ".yaml"), &o, &odas);
    EXPECT_EQ(o.tracer.N_d, N_d) << method;
    EXPECT_EQ(o.filter.likelihood, Likelihood::kSum) << method;  // the paper preset's
  }
  EXPECT_EQ(LoadScenario((dir / "run" / "scenario.yaml").string()).name, "static-clap-nlos");
}

}  // namespace
}  // namespace diffloc
