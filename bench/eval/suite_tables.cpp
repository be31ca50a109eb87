// diffloc: the paper suite's tables — views of its per-seed rows (WriteSuite, suite.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "bench/eval/paper_numbers.h"
#include "bench/eval/suite.h"
#include "bench/eval/suite_view.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/odas_reader.h"
#include "core/statistics.h"

namespace diffloc::suite_internal {
namespace {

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
    md << "| " << s.name << " | " << s.frontend;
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
    md << "| " << s.name << " | " << s.frontend;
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

// Scenarios with several sources (issue 28): the window's OSPA and each source's error after the
// assignment, for the diffloc preset (which tracks up to that many sources) beside the paper's
// one filter.
std::string SourcesTable(const SuiteView& view) {
  std::ostringstream md;
  bool any = false;
  for (const Scenario& s : view.scenarios()) {
    if (s.sources.size() < 2) continue;
    if (!any)
      md << "\nScenarios with several sources (issue 28): the cut-off error above is each window's "
            "OSPA (order 1,\nc = "
         << FormatNumber(view.cutoff_m)
         << " m) between the estimates and the sources that sound in it; here each source's "
            "error after\nthe window's optimal assignment (min(error, c), c when no estimate is "
            "assigned to it), median [IQR]\nover seeds. The diffloc preset tracks up to as many "
            "sources as the scene holds (max_sources); the\npaper's method is one filter.\n\n"
         << "| scenario | source | paper DA-SSL | diffloc RA-SSL | diffloc DA-SSL |\n"
            "|---|---|---|---|---|\n";
    any = true;
    for (std::size_t k = 0; k < s.sources.size(); ++k) {
      md << "| " << s.name << " | " << k << " (" << s.sources[k].signal << ")";
      for (const auto& [preset, da] : std::vector<std::pair<std::string, bool>>{
               {"paper", true}, {"diffloc", false}, {"diffloc", true}}) {
        std::vector<double> e;
        if (const Group* g = view.Find(s.name, preset, da))
          for (const SuiteRow* r : g->rows) {
            const auto& per = r->metrics.score.per_source;
            if (k < per.size() && per[k].active_windows > 0) e.push_back(per[k].cutoff_error_m);
          }
        md << " | " << SpreadCell(SpreadOf(e), view.seeds);
      }
      md << " |\n";
    }
  }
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
      md << "| " << s.name << " | " << s.frontend << " | " << FormatNumber(e) << " | " << a.claps
         << " | " << pct(a.first_edge, a.claps) << " / " << pct(a.first_surface, a.claps) << " / "
         << pct(a.first_unexplained, a.claps) << " | " << pct(a.any_edge, a.claps) << " | "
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

}  // namespace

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
     << SourcesTable(view) << ArrivalsTable(view) << OnsetTable(view)
     << "\nPer-seed rows: paper_suite_seeds.csv. Timings are measured by Google Benchmark "
        "(`diffloc_microbench`,\nmicrobench.json, written by the same main command), not "
        "here.\n";
  return md.str();
}

std::string ReadmeTable(const SuiteView& view) {
  std::vector<const Scenario*> rows;
  for (const Scenario& s : view.scenarios())
    if (PaperNumbers(s.name)) rows.push_back(&s);
  if (rows.empty())
    for (const Scenario& s : view.scenarios()) rows.push_back(&s);
  std::ostringstream md;
  md << "| scenario | An et al. RA / DA (mean error)" << kMethodHeader << "\n"
     << "|---|---|---|---|---|---|\n";
  for (const Scenario* s : rows) {
    const std::optional<PaperRow> paper = PaperNumbers(s->name);
    md << "| " << s->name << " | "
       << (paper ? FormatNumber(paper->ra) + " / " + FormatNumber(paper->da) : "–");
    MethodCells(md, view, s->name,
                [&](const Group& g) { return SpreadCell(g.Of(Cutoff), view.seeds); });
    md << " |\n";
  }
  md << "\nCut-off error (c = " << FormatNumber(view.cutoff_m) << " m), median [IQR] over "
     << view.seeds << " seeds; the paper's cases through each front end.\n";
  return md.str();
}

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
        table << "| | " << s.name << " (" << s.frontend << "), " << preset << " | "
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

}  // namespace diffloc::suite_internal
