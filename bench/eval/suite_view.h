// diffloc: the paper suite's per-seed rows grouped for its tables and files — internal to
// WriteSuite (bench/eval/suite.h): suite_tables.cpp writes the Markdown tables, suite_files.cpp
// the machine-readable files and the folder.
#pragma once

#include <cmath>
#include <map>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "bench/eval/suite.h"
#include "core/statistics.h"
#include "scenarios/localizer_preset.h"

namespace diffloc::suite_internal {

inline double Cutoff(const SuiteRow& r) { return r.metrics.score.cutoff_error_m; }
inline double L2(const SuiteRow& r) { return r.metrics.score.mean_l2_m; }
inline double L2Nlos(const SuiteRow& r) { return r.metrics.score.mean_l2_nlos_m; }
inline double Fraction(const SuiteRow& r) { return r.metrics.score.fraction_estimated; }
inline double Direct(const SuiteRow& r) { return r.metrics.mean_direct; }
inline double Reflection(const SuiteRow& r) { return r.metrics.mean_reflection; }
inline double Diffraction(const SuiteRow& r) { return r.metrics.mean_diffraction; }
inline double TraceMs(const SuiteRow& r) { return r.trace_ms_median; }
inline double FilterMs(const SuiteRow& r) { return r.filter_ms_median; }

inline std::string Pct(double v) { return FormatNumber(100 * v, "%.0f %%"); }

// The rows of one (scenario, preset, method, N_d, sweep or not): one per seed.
struct Group {
  std::vector<const SuiteRow*> rows;
  Spread Of(double (*get)(const SuiteRow&)) const {
    std::vector<double> v;
    for (const SuiteRow* r : rows) v.push_back(get(*r));
    return SpreadOf(v);
  }
};

// The suite's rows grouped by what the tables show.
class SuiteView {
 public:
  SuiteView(const SuiteResults& results, const SuiteOptions& options)
      : seeds(options.seeds), N_d(options.N_d), cutoff_m(options.cutoff_m), results_(results) {
    for (const SuiteRow& r : results.rows)
      groups_[{r.scenario, r.preset, r.metrics.method, r.metrics.N_d, r.nd_sweep}].rows.push_back(
          &r);
  }
  const Group* Find(const std::string& scenario, const std::string& preset,
                    const std::string& method, int nd, bool nd_sweep = false) const {
    const auto it = groups_.find({scenario, preset, method, nd, nd_sweep});
    return it == groups_.end() ? nullptr : &it->second;
  }
  // The suite's own methods: RA-SSL (N_d = 0) or DA-SSL (N_d).
  const Group* Find(const std::string& scenario, const std::string& preset, bool da) const {
    return Find(scenario, preset, da ? "DA-SSL" : "RA-SSL", da ? N_d : 0);
  }
  const std::vector<Scenario>& scenarios() const { return results_.scenarios; }
  const SuiteResults& results() const { return results_; }

  const int seeds, N_d;
  const double cutoff_m;

 private:
  const SuiteResults& results_;
  std::map<std::tuple<std::string, std::string, std::string, int, bool>, Group> groups_;
};

// "median [q25, q75]" with "(k/n)" when only k seeds gave a value.
inline std::string SpreadCell(const Spread& s, int seeds) {
  std::string cell = FormatSpread(s);
  if (s.n > 0 && s.n < seeds)
    cell += " (" + std::to_string(s.n) + "/" + std::to_string(seeds) + ")";
  return cell;
}

// The four method columns of one scenario: paper RA, paper DA, diffloc RA, diffloc DA.
template <typename CellOf>
void MethodCells(std::ostream& md, const SuiteView& view, const std::string& scenario,
                 CellOf cell) {
  for (const std::string& preset : PresetNames())
    for (const bool da : {false, true}) {
      const Group* g = view.Find(scenario, preset, da);
      md << " | " << (g ? cell(*g) : "–");
    }
}

inline const char* const kMethodHeader =
    " | paper RA-SSL | paper DA-SSL | diffloc RA-SSL | diffloc DA-SSL |";

// e_RA / e_DA − 1 of the medians of `get` under `preset`.
inline std::string Improvement(const SuiteView& view, const std::string& scenario,
                               const std::string& preset, double (*get)(const SuiteRow&)) {
  const Group* ra = view.Find(scenario, preset, false);
  const Group* da = view.Find(scenario, preset, true);
  if (!ra || !da) return "–";
  return FormatNumber(100 * (ra->Of(get).median / da->Of(get).median - 1), "%.0f %%");
}

// "A" when a's median is lower than b's by more than 0.005 m, "B" when b's is, "=" otherwise;
// "–" when either has none.
inline std::string Better(const Group* a, const Group* b, double (*get)(const SuiteRow&),
                          const char* name_a, const char* name_b) {
  if (!a || !b) return "–";
  const double x = a->Of(get).median, y = b->Of(get).median;
  if (!std::isfinite(x) || !std::isfinite(y)) return "–";
  if (x < y - 0.005) return name_a;
  if (y < x - 0.005) return name_b;
  return "=";
}

// paper_suite.md: the suite's tables (cut-off error, verdicts, mean errors, rays, arrivals,
// onsets).
std::string SuiteMarkdown(const SuiteView& view);

// readme_table.md, which `bench --readme` puts into the README: the cut-off error of the paper's
// cases (every scenario when none of them ran) under both presets, beside the paper's numbers.
std::string ReadmeTable(const SuiteView& view);

// paper_table.md: the paper's Table I with our rows beside it.
std::string PaperTable(const SuiteView& view);

}  // namespace diffloc::suite_internal
