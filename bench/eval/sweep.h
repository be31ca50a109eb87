// diffloc: parameter sweeps — a grid over localizer, front-end and scenario keys, each cell run
// over seeds, written atomically as it finishes, so that a killed sweep resumes where it stopped
// and slices of it (--shard i/N) run on other machines and merge into the same table.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench/eval/scoring.h"

namespace diffloc {

// One swept key and its values, as given: "N_d=0,5,10". A key is a localizer key
// (LocalizerParamNames(), e.g. N_d, epsilon, sigma_w, N_p, preset), the front-end axis
// (kFrontEndAxis: "frontend=geometric,onset" hears each scenario through each front end, as the
// built-in grid does, before any other scenario key applies) or else a scenario key: a dotted
// path into the scenario's resolved YAML (duration_s, frontend.audio.snr_db,
// room.ceiling_material, source.level_db, …), checked as in a scenario file.
inline constexpr const char* kFrontEndAxis = "frontend";

struct SweepParam {
  std::string key;
  std::vector<std::string> values;
  bool localizer = false;  // a localizer key (else a scenario key)
};

// Parses "key=v1,v2,…"; InputError naming the option otherwise.
SweepParam ParseSweepParam(const std::string& text);

struct SweepSpec {
  std::vector<std::string> scenarios;  // built-in names or YAML files
  std::vector<SweepParam> params;
  int seeds = 10;
  std::string preset = "diffloc";     // the base of every cell's localizer options
  int N_d = 5;                        // DA-SSL's N_d when N_d is not swept (RA-SSL is N_d = 0)
  double cutoff_m = kDefaultCutoffM;  // the cut-off error's c (DESIGN §8)

  std::string ToJson() const;  // sweep.json: what the folder holds
};

struct SweepRunOptions {
  int jobs = 1;
  int shard_index = 0, shard_count = 1;  // run the groups with index % count == index
  bool progress = false;
};

// "i/N" with 0 ≤ i < N; InputError otherwise.
void ParseShard(const std::string& text, int* index, int* count);

struct SweepSummary {
  int cells = 0, ran = 0, skipped = 0;  // in this shard: all, run now, already done
  bool complete = false;                // every cell of the whole grid is in the folder
};

// Runs the spec's cells of this shard into dir/cells/, skipping finished ones; writes
// dir/sweep.json first (a folder holding another sweep is refused) and, when the whole grid is
// done, dir/sweep.csv (per seed) and dir/sweep.md (median [IQR] over seeds).
SweepSummary RunSweep(const SweepSpec& spec, const SweepRunOptions& options,
                      const std::filesystem::path& dir, std::ostream& progress_out);

// Joins the cells of `dirs` (slices of one sweep: equal sweep.json) into out/sweep.csv and
// out/sweep.md — byte for byte what an unsharded run writes. InputError when they hold different
// sweeps or cells are missing.
void MergeSweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace diffloc
