// diffloc: one localizer run's numbers as one CSV row — the one format of the suite's and the
// sweep's per-seed files (paper_suite_seeds.csv, nd_sweep_seeds.csv, sweep.csv), written here and
// read back here by column name.
#pragma once

#include <string>
#include <vector>

#include "bench/eval/experiment.h"
#include "bench/eval/scoring.h"
#include "core/csv.h"

namespace diffloc {

struct RunMetrics {
  std::string method;  // "RA-SSL" or "DA-SSL"
  int N_d = 0;
  Score score;
  double mean_direct = 0, mean_reflection = 0, mean_diffraction = 0;  // rays per window with sound
  long long rays_cut = 0;
};

// The numbers of one run (its timings are not part of them: they change from run to run).
RunMetrics MetricsOf(const MethodRun& run);

// The metric columns in the order MetricsCsvRow writes them, joined by commas.
std::string MetricsCsvHeader();

// One run's metric fields, comma-separated, no line end. NaN prints as "nan".
std::string MetricsCsvRow(const RunMetrics& metrics);

// The metrics of row `row` of `table`, whose header holds every metric column (anywhere).
// Throws InputError "FILE:LINE: …" for a missing column or a field that is not a number.
RunMetrics MetricsFromCsvRow(const CsvTable& table, std::size_t row);

// `v` formatted with printf's `format` (one number: no buffer to overflow).
std::string FormatField(double v, const char* format);

}  // namespace diffloc
