// The per-run metrics row (bench/eval/run_metrics.h): written and read back by column name.
#include "bench/eval/run_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace diffloc {
namespace {

RunMetrics Sample() {
  RunMetrics m;
  m.method = "DA-SSL";
  m.N_d = 5;
  m.score.cutoff_m = 2.0;
  m.score.cutoff_error_m = 0.6512;
  m.score.mean_l2_m = 0.314;
  m.score.mean_l2_nlos_m = NAN;
  m.score.fraction_estimated = 0.8;
  m.score.active_windows = 30;
  m.score.estimated_windows = 24;
  m.score.nlos_windows = 0;
  m.score.nlos_estimated = 0;
  m.mean_direct = 15.83;
  m.mean_reflection = 47.5;
  m.mean_diffraction = 0.25;
  m.rays_cut = 12345678901LL;
  return m;
}

// Reading `text` (file `origin`) must fail with an InputError whose message holds `expected`.
void ExpectReadError(const std::string& text, const std::string& origin,
                     const std::string& expected) {
  try {
    MetricsFromCsvRow(ParseCsv(text, origin), 0);
    ADD_FAILURE() << "no error for " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(RunMetrics, RoundTripsThroughCsvByColumnName) {
  const RunMetrics m = Sample();
  // Columns in another order, with other columns around them, are still found by name.
  const std::string header = "scenario," + MetricsCsvHeader() + ",extra";
  const std::string row = "s," + MetricsCsvRow(m) + ",x";
  EXPECT_NE(MetricsCsvRow(m).find(",0.6512,0.3140,nan,0.8000,30,24,0,0,"), std::string::npos)
      << MetricsCsvRow(m);
  const CsvTable table = ParseCsv(header + "\n" + row + "\n", "cells.csv");
  const RunMetrics back = MetricsFromCsvRow(table, 0);
  EXPECT_EQ(back.method, "DA-SSL");
  EXPECT_EQ(back.N_d, 5);
  EXPECT_DOUBLE_EQ(back.score.cutoff_error_m, 0.6512);
  EXPECT_DOUBLE_EQ(back.score.mean_l2_m, 0.314);
  EXPECT_TRUE(std::isnan(back.score.mean_l2_nlos_m));
  EXPECT_EQ(back.score.active_windows, 30);
  EXPECT_EQ(back.score.estimated_windows, 24);
  EXPECT_DOUBLE_EQ(back.mean_reflection, 47.5);
  EXPECT_EQ(back.rays_cut, 12345678901LL);
  EXPECT_EQ(MetricsCsvRow(back), MetricsCsvRow(m));
}

TEST(RunMetrics, EachSourcesErrorAndWindowsRoundTrip) {
  RunMetrics m = Sample();
  m.score.per_source = {{30, 28, 0.4321}, {12, 0, 2.0}};
  const std::string row = MetricsCsvRow(m);
  EXPECT_NE(row.find(",0.4321/28/30;2.0000/0/12"), std::string::npos) << row;
  const RunMetrics back =
      MetricsFromCsvRow(ParseCsv(MetricsCsvHeader() + "\n" + row + "\n", "c.csv"), 0);
  ASSERT_EQ(back.score.per_source.size(), 2u);
  EXPECT_DOUBLE_EQ(back.score.per_source[0].cutoff_error_m, 0.4321);
  EXPECT_EQ(back.score.per_source[0].assigned_windows, 28);
  EXPECT_EQ(back.score.per_source[1].active_windows, 12);
  std::string bad = row;
  bad.replace(bad.find(";2.0000/0/12"), 12, ";2.0000/12");
  ExpectReadError(MetricsCsvHeader() + "\n" + bad + "\n", "d.csv",
                  "d.csv:2: per_source: '2.0000/12' is not");
}

TEST(RunMetrics, AMissingColumnOrABadFieldNamesFileLineAndColumn) {
  const std::string row = MetricsCsvRow(Sample());
  ExpectReadError("method\nDA-SSL\n", "a.csv", "a.csv: no column 'N_d'");
  std::string bad = row;
  bad.replace(bad.find(",30,"), 4, ",3.5,");
  ExpectReadError(MetricsCsvHeader() + "\n" + bad + "\n", "b.csv",
                  "b.csv:2: active_windows: '3.5' is not a whole number");
}

}  // namespace
}  // namespace diffloc
