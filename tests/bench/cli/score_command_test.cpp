// `diffloc score` and the cut-off error on the command line (DESIGN §8): "no estimate" instead
// of NaN, a bad --cutoff-m rejected, and `run`'s cut-off column equal to a hand computation from
// the estimates.csv and truth.csv it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/csv.h"
#include "tests/bench/cli/cli_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::CliResult;
using testing::RunDiffloc;

const char* const kTruth = "t,x,y,z,active,los\n0.1,1,1,1,1,0\n0.3,1,1,1,1,0\n0.5,1,1,1,0,0\n";

TEST(ScoreCommand, SaysNoEstimateInsteadOfNan) {
  testing::TempDir dir;
  testing::WriteText(dir / "truth.csv", kTruth);
  testing::WriteText(dir / "est.csv",
                     "t,x,y,z,converged,gv,n_direct,n_reflection,n_diffraction,trace_ms,"
                     "filter_ms\n0.1,0,0,0,0,0,1,0,0,0,0\n0.3,0,0,0,0,0,1,0,0,0,0\n");
  const CliResult r = RunDiffloc({"score", "--estimates", (dir / "est.csv").string(), "--truth",
                                  (dir / "truth.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean L2 error: no estimate in any of the 2 windows with sound"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("cut-off error: 2.000 m over 2 windows"), std::string::npos) << r.out;
  const CliResult c = RunDiffloc({"score", "--estimates", (dir / "est.csv").string(), "--truth",
                                  (dir / "truth.csv").string(), "--cutoff-m", "3"});
  EXPECT_NE(c.out.find("cut-off error: 3.000 m"), std::string::npos) << c.out;
}

TEST(ScoreCommand, ABadCutoffIsAnInputError) {
  testing::TempDir dir;
  testing::WriteText(dir / "truth.csv", kTruth);
  for (const char* bad : {"0", "-2", "nan"}) {
    const CliResult r = RunDiffloc({"score", "--estimates", (dir / "truth.csv").string(), "--truth",
                                    (dir / "truth.csv").string(), "--cutoff-m", bad});
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_NE(r.err.find("--cutoff-m"), std::string::npos) << r.err;
  }
  const CliResult run = RunDiffloc({"run", "static-clap-los", "--cutoff-m", "0"});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("--cutoff-m = 0"), std::string::npos) << run.err;
}

// The cut-off error of one seed, computed here from the files `run --out` writes: every window
// whose 0.2 s holds an active truth sample counts min(error, c) at the truth sample nearest its
// centre, or c without an estimate.
double HandCutoff(const std::filesystem::path& estimates, const std::filesystem::path& truth,
                  double c) {
  const CsvTable e = ReadCsvFile(estimates), t = ReadCsvFile(truth);
  double sum = 0;
  int windows = 0;
  for (const auto& row : e.rows) {
    const double te = std::stod(row[e.Column("t")]);
    const bool converged = row[e.Column("converged")] == "1";
    bool active = false;
    double best_dt = INFINITY, error = 0;
    for (const auto& s : t.rows) {
      const double ts = std::stod(s[t.Column("t")]);
      if (ts >= te - 0.1 && ts < te + 0.1 && s[t.Column("active")] == "1") active = true;
      if (converged && std::abs(ts - te) < best_dt) {
        best_dt = std::abs(ts - te);
        double d2 = 0;
        for (const char* k : {"x", "y", "z"}) {
          const double d = std::stod(row[e.Column(k)]) - std::stod(s[t.Column(k)]);
          d2 += d * d;
        }
        error = std::sqrt(d2);
      }
    }
    if (!active) continue;
    ++windows;
    sum += converged ? std::min(error, c) : c;
  }
  return sum / windows;
}

TEST(ScoreCommand, RunsCutoffColumnEqualsAHandComputationFromItsFiles) {
  testing::TempDir dir;
  const CliResult r = RunDiffloc(
      {"run", "static-clap-nlos", "--seeds", "1", "--jobs", "1", "--out", dir.path().string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cut-off error"), std::string::npos) << r.out;
  const CsvTable summary = ReadCsvFile(dir / "summary.csv");
  ASSERT_EQ(summary.rows.size(), 2u);
  for (const auto& row : summary.rows) {
    const std::string seed = row[summary.Column("seed")];
    const std::filesystem::path seed_dir = dir / ("seed-" + seed);
    const double hand =
        HandCutoff(seed_dir / ("estimates-" + row[summary.Column("method")] + ".csv"),
                   seed_dir / "truth.csv", 2.0);
    const double column = std::stod(row[summary.Column("cutoff_error_m")]);
    EXPECT_NEAR(column, hand, 1e-4) << row[summary.Column("method")];  // the column has 4 digits
    EXPECT_GT(column, 0.0);
    EXPECT_LT(column, 2.0);
  }
}

}  // namespace
}  // namespace diffloc
