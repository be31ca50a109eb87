// `diffloc run`: one scenario end to end over seeds, its summary and files, and the speed of
// sound it localizes at.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tests/bench/cli/cli_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::CliResult;
using testing::RunDiffloc;

TEST(RunCommand, SummarisesOneScenarioOverSeeds) {
  testing::TempDir dir;
  const CliResult r = RunDiffloc({"run", "static-clap-nlos", "--seeds", "2", "--preset", "paper",
                                  "--out", (dir / "run").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("static-clap-nlos (geometric front end, 30 s), preset paper, 2 seed(s)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("RA-SSL: cut-off error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("improvement"), std::string::npos);
  for (const char* f : {"summary.csv", "seed-1/truth.csv", "seed-2/estimates-DA-SSL.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "run" / f)) << f;
  const CliResult one = RunDiffloc({"run", "static-clap-nlos", "--seeds", "1", "--nd", "3"});
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(one.out.find("DA-SSL (N_d=3)"), std::string::npos) << one.out;
  EXPECT_EQ(one.out.find("RA-SSL"), std::string::npos);
  const CliResult bad = RunDiffloc({"run", "static-clap-nlos", "--preset", "fast"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("'fast' is not a preset"), std::string::npos) << bad.err;
}

// The localizer hears at the scene's speed of sound (349.0 m/s at 30 °C), unless the parameter
// file names one; params-*.yaml records the speed used.
TEST(RunCommand, LocalizesAtTheScenesSpeedOfSoundUnlessTheParametersNameOne) {
  testing::TempDir dir;
  testing::WriteText(dir / "warm.yaml",
                     "name: warm\ndescription: the paper's room at 30 C\nduration_s: 2\nseed: 2\n"
                     "room: {builtin: paper}\nsource: {signal: clap, position: [1.5, 5.0, 1.2]}\n"
                     "robot: {position: [3.5, 1.4, 0.6]}\nsimulation: {temperature_c: 30}\n");
  testing::WriteText(dir / "c.yaml", "speed_of_sound: 340\n");
  const auto speed = [&](const std::filesystem::path& run) {
    const std::string yaml = testing::ReadText(run / "params-DA-SSL.yaml");
    const std::size_t at = yaml.find("\nspeed_of_sound: ");
    EXPECT_NE(at, std::string::npos) << yaml;
    return at == std::string::npos ? 0.0 : std::stod(yaml.substr(at + 17));
  };
  const std::string warm = (dir / "warm.yaml").string();
  ASSERT_EQ(RunDiffloc({"run", warm, "--seeds", "1", "--out", (dir / "a").string()}).code, 0);
  EXPECT_NEAR(speed(dir / "a"), 331.3 * std::sqrt(1 + 30 / 273.15), 0.05);
  ASSERT_EQ(RunDiffloc({"run", warm, "--seeds", "1", "--params", (dir / "c.yaml").string(), "--out",
                        (dir / "b").string()})
                .code,
            0);
  EXPECT_EQ(speed(dir / "b"), 340.0);
}

}  // namespace
}  // namespace diffloc
