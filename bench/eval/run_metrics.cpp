#include "bench/eval/run_metrics.h"

#include <cmath>
#include <cstdio>
#include <type_traits>
#include <variant>

#include "core/csv.h"
#include "core/error.h"
#include "core/string_format.h"

namespace diffloc {
namespace {

// One column: its name, the field it holds, and the printf format of a real number.
using Field = std::variant<std::string*, int*, long long*, double*, std::vector<Score::PerSource>*>;
struct MetricColumn {
  const char* name;
  Field (*field)(RunMetrics*);
  const char* format = nullptr;  // for a double
};

const std::vector<MetricColumn>& Columns() {
  static const std::vector<MetricColumn> kColumns = {
      {"method", [](RunMetrics* m) -> Field { return &m->method; }},
      {"N_d", [](RunMetrics* m) -> Field { return &m->N_d; }},
      {"cutoff_m", [](RunMetrics* m) -> Field { return &m->score.cutoff_m; }, "%.2f"},
      {"cutoff_error_m", [](RunMetrics* m) -> Field { return &m->score.cutoff_error_m; }, "%.4f"},
      {"mean_l2_m", [](RunMetrics* m) -> Field { return &m->score.mean_l2_m; }, "%.4f"},
      {"mean_l2_nlos_m", [](RunMetrics* m) -> Field { return &m->score.mean_l2_nlos_m; }, "%.4f"},
      {"fraction_estimated", [](RunMetrics* m) -> Field { return &m->score.fraction_estimated; },
       "%.4f"},
      {"active_windows", [](RunMetrics* m) -> Field { return &m->score.active_windows; }},
      {"estimated_windows", [](RunMetrics* m) -> Field { return &m->score.estimated_windows; }},
      {"nlos_windows", [](RunMetrics* m) -> Field { return &m->score.nlos_windows; }},
      {"nlos_estimated", [](RunMetrics* m) -> Field { return &m->score.nlos_estimated; }},
      {"mean_direct_rays", [](RunMetrics* m) -> Field { return &m->mean_direct; }, "%.2f"},
      {"mean_reflection_rays", [](RunMetrics* m) -> Field { return &m->mean_reflection; }, "%.2f"},
      {"mean_diffraction_rays", [](RunMetrics* m) -> Field { return &m->mean_diffraction; },
       "%.2f"},
      {"rays_cut", [](RunMetrics* m) -> Field { return &m->rays_cut; }},
      // Each true source's cut-off error (m) after assignment, its assigned and active windows:
      // "e/assigned/active", ';' between sources (one entry for a lone source).
      {"per_source", [](RunMetrics* m) -> Field { return &m->score.per_source; }, "%.4f"},
  };
  return kColumns;
}

long long WholeNumber(const std::string& text, const std::string& where, const char* name) {
  const double v = CsvNumber(text, where, name);
  if (std::abs(v) > 9e15 || v != std::floor(v))
    throw InputError(where + name + ": '" + text + "' is not a whole number");
  return static_cast<long long>(v);
}

std::string PerSourceField(const std::vector<Score::PerSource>& per, const char* format) {
  std::string text;
  for (const Score::PerSource& p : per)
    text += (text.empty() ? "" : ";") + FormatField(p.cutoff_error_m, format) + "/" +
            std::to_string(p.assigned_windows) + "/" + std::to_string(p.active_windows);
  return text;
}

std::vector<Score::PerSource> PerSourceFromField(const std::string& text, const std::string& where,
                                                 const char* name) {
  std::vector<Score::PerSource> per;
  if (text.empty()) return per;
  for (const std::string& entry : SplitFields(text, ';')) {
    const std::vector<std::string> f = SplitFields(entry, '/');
    if (f.size() != 3)
      throw InputError(where + name + ": '" + entry +
                       "' is not error/assigned windows/active windows");
    Score::PerSource p;
    p.cutoff_error_m = CsvNumber(f[0], where, name, /*allow_missing=*/true);
    p.assigned_windows = static_cast<int>(WholeNumber(f[1], where, name));
    p.active_windows = static_cast<int>(WholeNumber(f[2], where, name));
    per.push_back(p);
  }
  return per;
}

}  // namespace

std::string FormatField(double v, const char* format) {
  std::string text = StringPrintf(format, v);
  return text;
}

RunMetrics MetricsOf(const MethodRun& run) {
  return {run.method,           run.N_d,     run.score, run.mean_direct, run.mean_reflection,
          run.mean_diffraction, run.rays_cut};
}

std::string MetricsCsvHeader() {
  std::string header;
  for (const MetricColumn& c : Columns())
    header += (header.empty() ? "" : ",") + std::string(c.name);
  return header;
}

std::string MetricsCsvRow(const RunMetrics& metrics) {
  RunMetrics m = metrics;  // the column table hands out fields of a mutable value
  std::string row;
  for (const MetricColumn& c : Columns()) {
    if (!row.empty()) row += ',';
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, std::string>)
            row += *field;
          else if constexpr (std::is_same_v<T, std::vector<Score::PerSource>>)
            row += PerSourceField(*field, c.format);
          else if constexpr (std::is_same_v<T, double>)
            row += FormatField(*field, c.format);
          else
            row += std::to_string(*field);
        },
        c.field(&m));
  }
  return row;
}

RunMetrics MetricsFromCsvRow(const CsvTable& table, std::size_t row) {
  RunMetrics m;
  const std::string where = table.origin + ":" + std::to_string(table.lines.at(row)) + ": ";
  for (const MetricColumn& c : Columns()) {
    const std::string& text = table.rows.at(row)[table.Column(c.name)];
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, std::string>)
            *field = text;
          else if constexpr (std::is_same_v<T, std::vector<Score::PerSource>>)
            *field = PerSourceFromField(text, where, c.name);
          else if constexpr (std::is_same_v<T, double>)
            *field = CsvNumber(text, where, c.name, /*allow_missing=*/true);
          else
            *field = static_cast<T>(WholeNumber(text, where, c.name));
        },
        c.field(&m));
  }
  return m;
}

}  // namespace diffloc
