// diffloc: the paper suite's tables — views of its per-seed rows (WriteSuite, suite.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "bench/eval/paper_numbers.h"
#include "bench/eval/statistics.h"
#include "bench/eval/suite.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/odas_reader.h"

namespace diffloc {
namespace {

double Cutoff(const SuiteRow& r) { return r.metrics.score.cutoff_error_m; }
double L2(const SuiteRow& r) { return r.metrics.score.mean_l2_m; }
double L2Nlos(const SuiteRow& r) { return r.metrics.score.mean_l2_nlos_m; }
double Fraction(const SuiteRow& r) { return r.metrics.score.fraction_estimated; }
double Direct(const SuiteRow& r) { return r.metrics.mean_direct; }
double Reflection(const SuiteRow& r) { return r.metrics.mean_reflection; }
double Diffraction(const SuiteRow& r) { return r.metrics.mean_diffraction; }
double TraceMs(const SuiteRow& r) { return r.trace_ms_median; }
double FilterMs(const SuiteRow& r) { return r.filter_ms_median; }

std::string Pct(double v) { return FormatNumber(100 * v, "%.0f %%"); }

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
std::string SpreadCell(const Spread& s, int seeds) {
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

const char* const kMethodHeader =
    " | paper RA-SSL | paper DA-SSL | diffloc RA-SSL | diffloc DA-SSL |";

// e_RA / e_DA − 1 of the medians of `get` under `preset`.
std::string Improvement(const SuiteView& view, const std::string& scenario,
                        const std::string& preset, double (*get)(const SuiteRow&)) {
  const Group* ra = view.Find(scenario, preset, false);
  const Group* da = view.Find(scenario, preset, true);
  if (!ra || !da) return "–";
  return FormatNumber(100 * (ra->Of(get).median / da->Of(get).median - 1), "%.0f %%");
}

// "A" when a's median is lower than b's by more than 0.005 m, "B" when b's is, "=" otherwise;
// "–" when either has none.
std::string Better(const Group* a, const Group* b, double (*get)(const SuiteRow&),
                   const char* name_a, const char* name_b) {
  if (!a || !b) return "–";
  const double x = a->Of(get).median, y = b->Of(get).median;
  if (!std::isfinite(x) || !std::isfinite(y)) return "–";
  if (x < y - 0.005) return name_a;
  if (y < x - 0.005) return name_b;
  return "=";
}

std::string CutoffTable(const SuiteView& view) {
  std::ostringstream md;
  md << "## Cut-off error\n\nEach cell: the median over seeds [interquartile range] of the "
        "cut-off error (m, DESIGN §8): per window\nwith sound, min(‖x̂ − x‖, c) with c = "
     << FormatNumber(view.cutoff_m)
     << " m, and c where the localizer reports nothing; per seed its mean over the\nwindows "
        "with sound. A method that stays silent scores c; it cannot look better than one that "
        "reports a\nusable position. Improvement = median e_RA / median e_DA − 1 of this "
        "error.\n\n"
     << "| scenario | front end" << kMethodHeader << " improvement paper / diffloc |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const Scenario& s : view.scenarios()) {
    md << "| " << s.name << " | " << FrontEndName(s.frontend);
    MethodCells(md, view, s.name,
                [&](const Group& g) { return SpreadCell(g.Of(Cutoff), view.seeds); });
    md << " | " << Improvement(view, s.name, "paper", Cutoff) << " / "
       << Improvement(view, s.name, "diffloc", Cutoff) << " |\n";
  }
  return md.str();
}

// Where judging by the cut-off error turns a comparison the other way from the mean error.
std::string VerdictTable(const SuiteView& view) {
  std::ostringstream md;
  md << "\n## Verdicts: mean error against cut-off error\n\nWhich of two methods has the lower "
        "median error (by more than 0.005 m; = otherwise), judged by the\nmean error over "
        "windows with an estimate and by the cut-off error; \"changed\" where the two differ.\n\n"
     << "| scenario | diffloc DA vs RA: mean | cut-off | | DA-SSL diffloc vs paper: mean | "
        "cut-off | | RA-SSL diffloc vs paper: mean | cut-off | |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  auto pair = [&](const Group* a, const Group* b, const char* na, const char* nb) {
    const std::string mean = Better(a, b, L2, na, nb), cut = Better(a, b, Cutoff, na, nb);
    const bool changed = mean != "–" && cut != "–" && mean != cut;
    return " | " + mean + " | " + cut + " | " + (changed ? "changed" : "");
  };
  for (const Scenario& s : view.scenarios()) {
    md << "| " << s.name
       << pair(view.Find(s.name, "diffloc", true), view.Find(s.name, "diffloc", false), "DA", "RA")
       << pair(view.Find(s.name, "diffloc", true), view.Find(s.name, "paper", true), "diffloc",
               "paper")
       << pair(view.Find(s.name, "diffloc", false), view.Find(s.name, "paper", false), "diffloc",
               "paper")
       << " |\n";
  }
  return md.str();
}

std::string MeanErrorTable(const SuiteView& view) {
  std::ostringstream md;
  md << "\n## Mean error over the windows with an estimate\n\nThe paper's measure: each cell "
        "the median over seeds of the mean L2 error (m) over windows with an\nestimate "
        "[interquartile range], and (k/n) when only k seeds gave any estimate. It rewards "
        "silence: read\nit with the share of windows below.\n\n"
     << "| scenario | front end" << kMethodHeader
     << " improvement paper / diffloc | An et al. RA / DA (NLOS part) |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const Scenario& s : view.scenarios()) {
    md << "| " << s.name << " | " << FrontEndName(s.frontend);
    MethodCells(md, view, s.name, [&](const Group& g) { return SpreadCell(g.Of(L2), view.seeds); });
    md << " | " << Improvement(view, s.name, "paper", L2) << " / "
       << Improvement(view, s.name, "diffloc", L2);
    std::string cell = "–";
    if (const auto paper = PaperNumbers(s.name)) {
      cell = FormatNumber(paper->ra) + " / " + FormatNumber(paper->da);
      if (std::isfinite(paper->ra_nlos))
        cell += " (" + FormatNumber(paper->ra_nlos) + " / " + FormatNumber(paper->da_nlos) + ")";
    }
    md << " | " << cell << " |\n";
  }
  md << "\nShare of active windows with an estimate (median over seeds):\n\n| scenario"
     << kMethodHeader << "\n|---|---|---|---|---|\n";
  for (const Scenario& s : view.scenarios()) {
    md << "| " << s.name;
    MethodCells(md, view, s.name, [](const Group& g) { return Pct(g.Of(Fraction).median); });
    md << " |\n";
  }
  md << "\nOut of line of sight only, for scenarios that are partly in view (median [IQR] of the "
        "mean L2 error over\nthe NLOS windows with an estimate):\n\n| scenario"
     << kMethodHeader << "\n|---|---|---|---|---|\n";
  for (const Scenario& s : view.scenarios()) {
    const Group* any = view.Find(s.name, "diffloc", false);
    if (!any || any->rows.empty()) continue;
    const Score& sc = any->rows.front()->metrics.score;
    if (sc.nlos_windows == 0 || sc.nlos_windows == sc.active_windows) continue;
    md << "| " << s.name;
    MethodCells(md, view, s.name,
                [&](const Group& g) { return SpreadCell(g.Of(L2Nlos), view.seeds); });
    md << " |\n";
  }
  return md.str();
}

std::string RaysTable(const SuiteView& view) {
  std::ostringstream md;
  md << "\nRays per window with sound (DA-SSL, preset diffloc, N_d = " << view.N_d
     << ", median over seeds; the paper: 18 direct,\n26 reflection, 184 diffraction on its static "
        "clapping case):\n\n"
     << "| scenario | direct | reflection | diffraction |\n|---|---|---|---|\n";
  for (const Scenario& s : view.scenarios())
    if (const Group* g = view.Find(s.name, "diffloc", true))
      md << "| " << s.name << " | " << FormatNumber(g->Of(Direct).median, "%.1f") << " | "
         << FormatNumber(g->Of(Reflection).median, "%.1f") << " | "
         << FormatNumber(g->Of(Diffraction).median, "%.1f") << " |\n";
  return md.str();
}

std::string ArrivalsTable(const SuiteView& view) {
  const SuiteResults& results = view.results();
  if (results.arrivals.empty()) return "";
  std::ostringstream md;
  const double threshold = OdasReadOptions{}.energy_threshold;
  md << "\nWhat each front end reports during a burst, out of line of sight (static scenes, "
        "first seed): directions\nwith E at or above the reader's threshold ("
     << FormatNumber(threshold)
     << "), or every peak (0), matched to the nearest path within "
        "10°.\nFirst: the strongest direction of the first hop whose strongest peak stands out "
        "of the noise (E at\nor above the threshold and twice the silent p99); any edge: "
        "bursts with a direction towards an\nobstacle edge (a path with a diffraction); all: "
        "every reported direction by kind.\nE: median over bursts of each burst's highest, and "
        "the 99th percentile of silent hops' highest.\n\n"
     << "| scenario | front end | E >= | bursts | first: edge / surface / none | any edge | all: "
        "edge / surface / none | E bursts | E silence p99 |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  auto pct = [](int k, int n) { return n > 0 ? Pct(static_cast<double>(k) / n) : "–"; };
  for (const Scenario& s : view.scenarios()) {
    const auto it = results.arrivals.find(s.name);
    if (it == results.arrivals.end()) continue;
    for (const auto& [e, a] : {std::pair{threshold, it->second.first}, {0.0, it->second.second}})
      md << "| " << s.name << " | " << FrontEndName(s.frontend) << " | " << FormatNumber(e) << " | "
         << a.claps << " | " << pct(a.first_edge, a.claps) << " / " << pct(a.first_surface, a.claps)
         << " / " << pct(a.first_unexplained, a.claps) << " | " << pct(a.any_edge, a.claps) << " | "
         << pct(a.edge, a.directions) << " / " << pct(a.surface, a.directions) << " / "
         << pct(a.unexplained, a.directions) << " | " << FormatNumber(a.burst_energy_median)
         << " | " << FormatNumber(a.silent_energy_p99) << " |\n";
  }
  return md.str();
}

std::string OnsetTable(const SuiteView& view) {
  const SuiteResults& results = view.results();
  if (results.onsets.empty()) return "";
  std::ostringstream md;
  md << "\nThe onset front end (DESIGN §6.5), out of line of sight (static scenes, every seed): "
        "per onset, where its first\narrival points (the nearest path within 10°: via an edge, "
        "off a surface, neither; % of the onsets with\narrivals), how many arrivals and "
        "distinct true paths it yields, and the median error of the delays after\na first "
        "arrival that matched a path. Each cell: the median over seeds [interquartile range]; "
        "per seed:\npaper_suite_onsets_seeds.csv.\n\n"
     << "| scenario | seeds | onsets | with arrivals | first via an edge (%) | first off a "
        "surface (%) | first neither (%) | arrivals per onset | distinct paths | delay error "
        "median (ms) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Scenario& sc : view.scenarios()) {
    const auto it = results.onsets.find(sc.name);
    if (it == results.onsets.end()) continue;
    auto over_seeds = [&](auto get, const char* format = "%.0f") {
      std::vector<double> v;
      for (const OnsetClasses& c : it->second) v.push_back(get(c));
      return FormatSpread(SpreadOf(v), format);
    };
    auto share = [](int k, int n) { return n > 0 ? 100.0 * k / n : NAN; };
    md << "| " << sc.name << " | " << it->second.size() << " | "
       << over_seeds([](const OnsetClasses& c) { return c.onsets; }) << " | "
       << over_seeds([](const OnsetClasses& c) { return c.with_arrivals; }) << " | "
       << over_seeds([&](const OnsetClasses& c) { return share(c.first_edge, c.with_arrivals); })
       << " | "
       << over_seeds([&](const OnsetClasses& c) { return share(c.first_surface, c.with_arrivals); })
       << " | " << over_seeds([&](const OnsetClasses& c) {
            return share(c.first_unexplained, c.with_arrivals);
          })
       << " | " << over_seeds([](const OnsetClasses& c) { return c.arrivals_mean; }, "%.1f")
       << " | " << over_seeds([](const OnsetClasses& c) { return c.distinct_paths_mean; }, "%.1f")
       << " | " << over_seeds([](const OnsetClasses& c) { return c.delay_error_median_ms; }, "%.2f")
       << " |\n";
  }
  return md.str();
}

std::string SuiteMarkdown(const SuiteView& view) {
  std::ostringstream md;
  md << "# diffloc paper suite\n\n"
     << "Generated by `diffloc bench` (the README's main command); do not edit by hand.\n"
     << "Every scenario over " << view.seeds << " seeds (a seed draws the clap timing, the "
     << "waveform, the tails, sensor and front-end\nnoise and the particle filter); localizer on "
        "the scenario's reconstructed mesh. Presets: paper = likelihood\nsum + convergence det "
        "(as published); diffloc = product + axis (the defaults). RA-SSL: N_d = 0; DA-SSL:\nN_d = "
     << view.N_d << ".\n\n"
     << CutoffTable(view) << VerdictTable(view) << MeanErrorTable(view) << RaysTable(view)
     << ArrivalsTable(view) << OnsetTable(view)
     << "\nPer-seed rows: paper_suite_seeds.csv. Timings are measured by Google Benchmark "
        "(`diffloc_microbench`,\nmicrobench.json, written by the same main command), not "
        "here.\n";
  return md.str();
}

nlohmann::ordered_json SpreadJson(const Spread& s) {
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
  };
  return {{"median", num(s.median)}, {"q25", num(s.q25)}, {"q75", num(s.q75)}};
}

// paper_suite.csv and paper_suite.json: the aggregates over seeds.
std::pair<std::string, std::string> Aggregates(const SuiteView& view) {
  std::ostringstream csv;
  csv << "scenario,frontend,preset,method,N_d,seeds,seeds_with_estimate,cutoff_m,"
         "median_cutoff_error_m,q25_cutoff_error_m,q75_cutoff_error_m,median_l2_m,q25_l2_m,"
         "q75_l2_m,median_l2_nlos_m,q25_l2_nlos_m,q75_l2_nlos_m,median_fraction_estimated,"
         "median_direct_rays,median_reflection_rays,median_diffraction_rays\n";
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  auto f = [](double v, const char* format = "%.4f") { return "," + FormatField(v, format); };
  for (const Scenario& s : view.scenarios())
    for (const std::string& preset : PresetNames())
      for (const bool da : {false, true}) {
        const Group* g = view.Find(s.name, preset, da);
        if (!g) continue;
        const char* method = da ? "DA-SSL" : "RA-SSL";
        const int nd = da ? view.N_d : 0;
        const Spread cut = g->Of(Cutoff), l2 = g->Of(L2), nlos = g->Of(L2Nlos);
        csv << s.name << ',' << FrontEndName(s.frontend) << ',' << preset << ',' << method << ','
            << nd << ',' << g->rows.size() << ',' << l2.n << f(view.cutoff_m, "%.2f")
            << f(cut.median) << f(cut.q25) << f(cut.q75) << f(l2.median) << f(l2.q25) << f(l2.q75)
            << f(nlos.median) << f(nlos.q25) << f(nlos.q75) << f(g->Of(Fraction).median)
            << f(g->Of(Direct).median, "%.2f") << f(g->Of(Reflection).median, "%.2f")
            << f(g->Of(Diffraction).median, "%.2f") << "\n";
        json.push_back({{"scenario", s.name},
                        {"frontend", FrontEndName(s.frontend)},
                        {"preset", preset},
                        {"method", method},
                        {"N_d", nd},
                        {"seeds", g->rows.size()},
                        {"seeds_with_estimate", l2.n},
                        {"cutoff_m", view.cutoff_m},
                        {"cutoff_error_m", SpreadJson(cut)},
                        {"l2_m", SpreadJson(l2)},
                        {"l2_nlos_m", SpreadJson(nlos)},
                        {"fraction_estimated", SpreadJson(g->Of(Fraction))["median"]},
                        {"mean_rays",
                         {{"direct", SpreadJson(g->Of(Direct))["median"]},
                          {"reflection", SpreadJson(g->Of(Reflection))["median"]},
                          {"diffraction", SpreadJson(g->Of(Diffraction))["median"]}}}});
      }
  return {csv.str(), json.dump(2) + "\n"};
}

// paper_table.md: the paper's Table I with our rows beside it.
std::string PaperTable(const SuiteView& view) {
  std::ostringstream table;
  table << "# Table I of An et al. beside diffloc\n\n"
        << "Generated by `diffloc bench`; do not edit by hand. Average L2 error (m). The paper's "
           "rows are its Table I;\nours are medians over "
        << view.seeds
        << " seeds of each seed's mean error over the windows with an estimate\n[interquartile "
           "range], for each front end and preset, with the share of windows that have one and "
           "the\ncut-off error (c = "
        << FormatNumber(view.cutoff_m)
        << " m; a window without an estimate counts c; the paper reports no such number).\n"
           "Improvement = e_RA / e_DA − 1 (of the medians of the mean error).\n\n"
        << "| case | rows | RA-SSL | DA-SSL | improvement | RA-SSL windows | DA-SSL windows | "
           "RA-SSL cut-off | DA-SSL cut-off |\n|---|---|---|---|---|---|---|---|---|\n";
  struct Case {
    const char* title;
    const char* base;
    bool nlos;
  };
  for (const Case& c : {Case{"static clap, NLOS", "static-clap-nlos", false},
                        Case{"static speech, NLOS", "static-speech-nlos", false},
                        Case{"moving clap", "moving-clap", false},
                        Case{"moving clap, NLOS part", "moving-clap", true}}) {
    const PaperRow p = *PaperNumbers(c.base);
    const double pra = c.nlos ? p.ra_nlos : p.ra, pda = c.nlos ? p.da_nlos : p.da;
    table << "| " << c.title << " | An et al. | " << FormatNumber(pra) << " | " << FormatNumber(pda)
          << " | " << FormatNumber(100 * (pra / pda - 1), "%.0f %%") << " | | | | |\n";
    for (const Scenario& s : view.scenarios()) {
      if (PaperCase(s.name) != c.base) continue;
      for (const std::string& preset : PresetNames()) {
        const Group* ra = view.Find(s.name, preset, false);
        const Group* da = view.Find(s.name, preset, true);
        if (!ra || !da) continue;
        const Spread sra = ra->Of(c.nlos ? L2Nlos : L2), sda = da->Of(c.nlos ? L2Nlos : L2);
        table << "| | " << s.name << " (" << FrontEndName(s.frontend) << "), " << preset << " | "
              << SpreadCell(sra, view.seeds) << " | " << SpreadCell(sda, view.seeds) << " | "
              << FormatNumber(100 * (sra.median / sda.median - 1), "%.0f %%");
        if (c.nlos)
          table << " | | | | |\n";  // the cut-off error is over every window with sound
        else
          table << " | " << Pct(ra->Of(Fraction).median) << " | " << Pct(da->Of(Fraction).median)
                << " | " << SpreadCell(ra->Of(Cutoff), view.seeds) << " | "
                << SpreadCell(da->Of(Cutoff), view.seeds) << " |\n";
      }
    }
  }
  return table.str();
}

struct NdSweepFiles {
  std::string md, csv, timing;
};

// nd_sweep.md / .csv / _timing.csv: the paper's Fig. 7, for the swept scenarios that ran.
NdSweepFiles NdSweep(const SuiteView& view, const SuiteOptions& options,
                     const std::vector<std::string>& swept) {
  std::ostringstream md, csv, timing;
  md << "# N_d sweep (the paper's Fig. 7)\n\n"
     << "Generated by `diffloc bench`; do not edit by hand. Median [IQR] over " << view.seeds
     << " seeds of the cut-off error (m; c = " << FormatNumber(view.cutoff_m)
     << " m) and of the mean\nL2 error over windows with an estimate, for N_d = 0 (RA-SSL) … "
     << options.nd_sweep_max
     << ". Per-window trace and filter times: nd_sweep_timing.csv\n(measured while the suite "
        "ran on every core: they vary between runs).\n\n";
  csv << "scenario,preset,N_d,seeds,seeds_with_estimate,median_cutoff_error_m,"
         "q25_cutoff_error_m,q75_cutoff_error_m,median_l2_m,q25_l2_m,q75_l2_m,"
         "median_fraction_estimated,median_diffraction_rays\n";
  timing << "scenario,preset,N_d,median_trace_ms,median_filter_ms\n";
  auto group = [&](const std::string& s, const std::string& preset, int nd) {
    return view.Find(s, preset, nd == 0 ? "RA-SSL" : "DA-SSL", nd, true);
  };
  using Get = double (*)(const SuiteRow&);
  for (const auto& [title, get] :
       {std::pair<const char*, Get>{"Cut-off error", Cutoff}, {"Mean error", L2}}) {
    md << "## " << title << "\n\n| N_d";
    for (const std::string& s : swept)
      for (const std::string& preset : PresetNames()) md << " | " << s << " " << preset;
    md << " |\n|---";
    for (std::size_t k = 0; k < swept.size() * PresetNames().size(); ++k) md << "|---";
    md << "|\n";
    for (int nd = 0; nd <= options.nd_sweep_max; ++nd) {
      md << "| " << nd;
      for (const std::string& s : swept)
        for (const std::string& preset : PresetNames()) {
          const Group* g = group(s, preset, nd);
          md << " | " << (g ? SpreadCell(g->Of(get), view.seeds) : "–");
        }
      md << " |\n";
    }
    md << "\n";
  }
  auto f = [](double v, const char* format = "%.4f") { return "," + FormatField(v, format); };
  for (const std::string& s : swept)
    for (const std::string& preset : PresetNames())
      for (int nd = 0; nd <= options.nd_sweep_max; ++nd) {
        const Group* g = group(s, preset, nd);
        if (!g) continue;
        const Spread cut = g->Of(Cutoff), l2 = g->Of(L2);
        csv << s << ',' << preset << ',' << nd << ',' << g->rows.size() << ',' << l2.n
            << f(cut.median) << f(cut.q25) << f(cut.q75) << f(l2.median) << f(l2.q25) << f(l2.q75)
            << f(g->Of(Fraction).median) << f(g->Of(Diffraction).median, "%.2f") << "\n";
        timing << s << ',' << preset << ',' << nd << f(g->Of(TraceMs).median)
               << f(g->Of(FilterMs).median) << "\n";
      }
  return {md.str(), csv.str(), timing.str()};
}

std::string RowsCsv(const std::vector<SuiteRow>& rows, bool nd_sweep) {
  std::ostringstream csv;
  csv << "scenario,frontend,preset,seed," << MetricsCsvHeader() << "\n";
  for (const SuiteRow& r : rows)
    if (r.nd_sweep == nd_sweep)
      csv << r.scenario << ',' << r.frontend << ',' << r.preset << ',' << r.seed << ','
          << MetricsCsvRow(r.metrics) << '\n';
  return csv.str();
}

// paper_suite_onsets_seeds.csv: each onset scenario's classes per seed (the onset table's rows).
std::string OnsetsCsv(const SuiteResults& results) {
  std::ostringstream csv;
  csv << "scenario,seed,onsets,with_arrivals,first_edge,first_surface,first_unexplained,"
         "arrivals_mean,distinct_paths_mean,delay_error_median_ms\n";
  for (const Scenario& s : results.scenarios) {
    const auto it = results.onsets.find(s.name);
    if (it == results.onsets.end()) continue;
    for (std::size_t k = 0; k < it->second.size(); ++k) {
      const OnsetClasses& c = it->second[k];
      csv << s.name << ',' << s.seed + k << ',' << c.onsets << ',' << c.with_arrivals << ','
          << c.first_edge << ',' << c.first_surface << ',' << c.first_unexplained << ','
          << FormatField(c.arrivals_mean, "%.4f") << ','
          << FormatField(c.distinct_paths_mean, "%.4f") << ','
          << (std::isfinite(c.delay_error_median_ms) ? FormatField(c.delay_error_median_ms, "%.4f")
                                                     : "")
          << "\n";
    }
  }
  return csv.str();
}

}  // namespace

std::string WriteSuite(const SuiteResults& results, const SuiteOptions& options,
                       const std::filesystem::path& dir) {
  const SuiteView view(results, options);
  std::vector<std::string> swept;
  for (const Scenario& s : results.scenarios)
    for (const std::string& name : options.nd_sweep_scenarios)
      if (s.name == name) swept.push_back(name);
  const std::string md = SuiteMarkdown(view);
  const auto [csv, json] = Aggregates(view);
  const NdSweepFiles nd = NdSweep(view, options, swept);

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create folder: " + ec.message());
  WriteFileAtomically(dir / "paper_suite.md", md);
  WriteFileAtomically(dir / "paper_suite.csv", csv);
  WriteFileAtomically(dir / "paper_suite.json", json);
  WriteFileAtomically(dir / "paper_suite_seeds.csv", RowsCsv(results.rows, false));
  WriteFileAtomically(dir / "paper_suite_onsets_seeds.csv", OnsetsCsv(results));
  WriteFileAtomically(dir / "paper_table.md", PaperTable(view));
  if (!swept.empty()) {
    WriteFileAtomically(dir / "nd_sweep.md", nd.md);
    WriteFileAtomically(dir / "nd_sweep.csv", nd.csv);
    WriteFileAtomically(dir / "nd_sweep_seeds.csv", RowsCsv(results.rows, true));
    WriteFileAtomically(dir / "nd_sweep_timing.csv", nd.timing);
  }
  return md;
}

}  // namespace diffloc
