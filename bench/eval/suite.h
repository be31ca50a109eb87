// diffloc: the paper suite — every scenario over seeds, both presets, RA-SSL and DA-SSL, the N_d
// sweep (the paper's Fig. 7) and the paper's Table I beside ours (DESIGN §8, issue 10).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench/eval/arrival_classification.h"
#include "bench/eval/experiment.h"
#include "bench/eval/run_metrics.h"

namespace diffloc {

struct SuiteOptions {
  std::vector<std::string> scenarios;  // built-in names or YAML files; empty: every built-in, in
                                       // the grid's order (scenarios/scenario_grid.h)
  int seeds = 10;                      // seeds scenario.seed, scenario.seed + 1, …
  int jobs = 1;
  int N_d = 5;  // DA-SSL's N_d
  // Scenarios (among `scenarios`) that also get the N_d sweep 0 … nd_sweep_max.
  std::vector<std::string> nd_sweep_scenarios{"static-clap-nlos", "partition-clap"};
  int nd_sweep_max = 10;
  double cutoff_m = kDefaultCutoffM;  // the cut-off error's c (DESIGN §8)
  bool progress = false;              // a progress line on `progress_out`
};

// One localizer run of one seed: a row of paper_suite_seeds.csv or nd_sweep_seeds.csv.
struct SuiteRow {
  std::string scenario, frontend, preset;
  std::uint64_t seed = 0;
  bool nd_sweep = false;  // a row of the N_d sweep rather than of the suite
  RunMetrics metrics;
  double trace_ms_median = 0, filter_ms_median = 0;  // timings: not compared between runs
};

struct SuiteResults {
  std::vector<Scenario> scenarios;  // in the order run
  std::vector<SuiteRow> rows;       // scenario, seed, then method order; identical for any jobs
  // Per static out-of-sight scenario, its first seed's arrival classes at E ≥ the reader's
  // threshold and at any E.
  std::map<std::string, std::pair<ArrivalClasses, ArrivalClasses>> arrivals;
  // Per static out-of-sight scenario with the onset front end, every seed's onset classes in
  // seed order.
  std::map<std::string, std::vector<OnsetClasses>> onsets;
  double seconds = 0;
};

// Runs every (scenario, seed) on `jobs` threads. Throws InputError for a bad scenario.
SuiteResults RunSuite(const SuiteOptions& options, std::ostream& progress_out);

// Writes (suite_tables.cpp) paper_suite.{md,csv,json}, paper_suite_seeds.csv,
// paper_suite_onsets_seeds.csv (its header alone when no onset scenario ran), paper_table.md,
// nd_sweep.{md,csv}, nd_sweep_seeds.csv and nd_sweep_timing.csv into `dir`, each atomically;
// returns the Markdown of paper_suite.md. Everything but the *_timing file is identical between
// runs.
std::string WriteSuite(const SuiteResults& results, const SuiteOptions& options,
                       const std::filesystem::path& dir);

}  // namespace diffloc
