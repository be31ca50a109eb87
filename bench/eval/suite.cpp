#include "bench/eval/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/eval/parallel.h"
#include "bench/eval/statistics.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/odas_reader.h"

namespace diffloc {
namespace {

// The paper's Table 1 (avg. L2 error, m): RA-SSL, DA-SSL, and for the moving source's NLOS part.
struct PaperRow {
  double ra, da, ra_nlos, da_nlos;
};
const std::map<std::string, PaperRow>& PaperNumbers() {
  static const std::map<std::string, PaperRow> kRows = {
      {"static-clap-nlos", {1.4, 0.6, NAN, NAN}},
      {"static-speech-nlos", {1.12, 0.82, NAN, NAN}},
      {"moving-clap", {1.15, 0.7, 1.83, 0.95}},
  };
  return kRows;
}

// The paper case a scenario reproduces: its name without a front-end suffix.
std::string PaperCase(std::string name) {
  for (const char* suffix : {"-srp", "-onset"})
    if (name.ends_with(suffix) && name.size() > std::strlen(suffix))
      return name.substr(0, name.size() - std::strlen(suffix));
  return name;
}

std::vector<Method> SuiteMethods(const SuiteOptions& options, bool nd_sweep,
                                 std::vector<bool>* is_sweep) {
  std::vector<Method> methods;
  for (const std::string& preset : PresetNames()) {
    const LocalizerOptions base = PresetOptions(*ParsePreset(preset));
    for (int N_d : {0, options.N_d}) {
      methods.push_back(MakeMethod(preset, base, N_d));
      is_sweep->push_back(false);
    }
  }
  if (nd_sweep)
    for (const std::string& preset : PresetNames()) {
      const LocalizerOptions base = PresetOptions(*ParsePreset(preset));
      for (int N_d = 0; N_d <= options.nd_sweep_max; ++N_d) {
        methods.push_back(MakeMethod(preset, base, N_d));
        is_sweep->push_back(true);
      }
    }
  return methods;
}

bool IsStaticOutOfSight(const Scenario& s, const SimulationResult& sim) {
  return s.source.track.IsStatic() && s.robot.track.IsStatic() && !sim.truth.empty() &&
         !sim.truth.front().los;
}

// Groups of rows (one per seed) by what the tables show.
using GroupKey = std::tuple<std::string, std::string, std::string, int, bool>;
GroupKey KeyOf(const SuiteRow& r) { return {r.scenario, r.preset, r.method, r.N_d, r.nd_sweep}; }

struct Group {
  std::vector<const SuiteRow*> rows;
  Spread Of(double (*get)(const SuiteRow&)) const {
    std::vector<double> v;
    for (const SuiteRow* r : rows) v.push_back(get(*r));
    return SpreadOf(v);
  }
};

double L2(const SuiteRow& r) { return r.score.mean_l2_m; }
double L2Nlos(const SuiteRow& r) { return r.score.mean_l2_nlos_m; }
double Fraction(const SuiteRow& r) { return r.score.fraction_estimated; }
double Direct(const SuiteRow& r) { return r.mean_direct; }
double Reflection(const SuiteRow& r) { return r.mean_reflection; }
double Diffraction(const SuiteRow& r) { return r.mean_diffraction; }
double TraceMs(const SuiteRow& r) { return r.trace_ms_median; }
double FilterMs(const SuiteRow& r) { return r.filter_ms_median; }

std::string Pct(double v) { return FormatNumber(100 * v, "%.0f %%"); }

// "median [q25, q75]" with "(k/n seeds)" when some seeds gave no estimate at all.
std::string ErrorCell(const Spread& s, int seeds) {
  std::string cell = FormatSpread(s);
  if (s.n > 0 && s.n < seeds)
    cell += " (" + std::to_string(s.n) + "/" + std::to_string(seeds) + ")";
  return cell;
}

std::string RowsCsv(const std::vector<SuiteRow>& rows, bool nd_sweep) {
  std::ostringstream csv;
  csv << "scenario,frontend,preset,method,N_d,seed,mean_l2_m,mean_l2_nlos_m,fraction_estimated,"
         "active_windows,estimated_windows,nlos_windows,nlos_estimated,mean_direct_rays,"
         "mean_reflection_rays,mean_diffraction_rays,rays_cut\n";
  for (const SuiteRow& r : rows) {
    if (r.nd_sweep != nd_sweep) continue;
    char line[640];
    std::snprintf(line, sizeof line,
                  "%s,%s,%s,%s,%d,%llu,%.4f,%.4f,%.4f,%d,%d,%d,%d,%.2f,%.2f,%.2f,%lld\n",
                  r.scenario.c_str(), r.frontend.c_str(), r.preset.c_str(), r.method.c_str(), r.N_d,
                  static_cast<unsigned long long>(r.seed), r.score.mean_l2_m,
                  r.score.mean_l2_nlos_m, r.score.fraction_estimated, r.score.active_windows,
                  r.score.estimated_windows, r.score.nlos_windows, r.score.nlos_estimated,
                  r.mean_direct, r.mean_reflection, r.mean_diffraction, r.rays_cut);
    csv << line;
  }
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
      char line[512];
      std::snprintf(line, sizeof line, "%s,%llu,%d,%d,%d,%d,%d,%.4f,%.4f,%s\n", s.name.c_str(),
                    static_cast<unsigned long long>(s.seed + k), c.onsets, c.with_arrivals,
                    c.first_edge, c.first_surface, c.first_unexplained, c.arrivals_mean,
                    c.distinct_paths_mean,
                    std::isfinite(c.delay_error_median_ms)
                        ? FormatNumber(c.delay_error_median_ms, "%.4f").c_str()
                        : "");
      csv << line;
    }
  }
  return csv.str();
}

}  // namespace

std::optional<std::pair<double, double>> PaperErrors(const std::string& scenario) {
  const auto it = PaperNumbers().find(PaperCase(scenario));
  if (it == PaperNumbers().end()) return std::nullopt;
  return std::pair{it->second.ra, it->second.da};
}

std::vector<std::string> SuiteScenarioNames() {
  // The paper's cases first (each front end beside the other), then what goes beyond it.
  static const std::vector<std::string> kFirst = {"static-clap-nlos",
                                                  "static-clap-nlos-srp",
                                                  "static-clap-nlos-onset",
                                                  "static-speech-nlos",
                                                  "static-speech-nlos-srp",
                                                  "moving-clap",
                                                  "moving-clap-srp",
                                                  "moving-clap-onset",
                                                  "static-clap-los",
                                                  "static-clap-los-srp",
                                                  "static-clap-nlos-tiled",
                                                  "static-clap-nlos-tiled-srp",
                                                  "static-clap-nlos-srp-furnished",
                                                  "static-clap-nlos-onset-furnished",
                                                  "static-clap-nlos-offplane-onset",
                                                  "static-clap-nlos-offplane-onset-furnished",
                                                  "partition-clap"};
  std::vector<std::string> names;
  const std::vector<std::string> builtin = BuiltinScenarioNames();
  for (const std::string& n : kFirst)
    if (std::find(builtin.begin(), builtin.end(), n) != builtin.end()) names.push_back(n);
  for (const std::string& n : builtin)
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  return names;
}

SuiteResults RunSuite(const SuiteOptions& options, std::ostream& progress_out) {
  const auto start = std::chrono::steady_clock::now();
  if (options.seeds < 1) throw InputError("--seeds must be at least 1");
  SuiteResults out;
  std::vector<PreparedScenario> prepared;
  const std::vector<std::string> names =
      options.scenarios.empty() ? SuiteScenarioNames() : options.scenarios;
  for (const std::string& name : names) {
    prepared.push_back(PrepareScenario(LoadScenario(name)));
    out.scenarios.push_back(prepared.back().scenario);
  }
  const std::set<std::string> sweep(options.nd_sweep_scenarios.begin(),
                                    options.nd_sweep_scenarios.end());
  // One task per (scenario, seed); each fills its own slot, so the order never depends on jobs.
  const std::size_t tasks = prepared.size() * options.seeds;
  std::vector<std::vector<SuiteRow>> slots(tasks);
  std::vector<std::optional<std::pair<ArrivalClasses, ArrivalClasses>>> arrivals(tasks);
  std::vector<std::optional<OnsetClasses>> onset_classes(tasks);
  Progress progress(progress_out, "diffloc bench", options.progress);
  ParallelFor(
      tasks, options.jobs,
      [&](std::size_t task) {
        const PreparedScenario& p = prepared[task / options.seeds];
        const int k = static_cast<int>(task % options.seeds);
        const std::uint64_t seed = p.scenario.seed + k;
        std::vector<bool> is_sweep;
        const std::vector<Method> methods =
            SuiteMethods(options, sweep.count(p.scenario.name) > 0, &is_sweep);
        const ExperimentResult r = RunSeed(p, seed, methods);
        for (std::size_t m = 0; m < r.runs.size(); ++m) {
          const MethodRun& run = r.runs[m];
          slots[task].push_back({p.scenario.name, FrontEndName(p.scenario.frontend), run.preset,
                                 run.method, run.N_d, seed, is_sweep[m], run.score, run.mean_direct,
                                 run.mean_reflection, run.mean_diffraction, run.rays_cut,
                                 run.trace_ms_median, run.filter_ms_median});
        }
        // What the front end reports out of sight: every hop's directions (issue 5's measure)
        // on the first seed, the onsets' arrivals (issue 11's) on every seed.
        const bool onsets = p.scenario.signal.onset.enabled;
        if ((k == 0 || onsets) && IsStaticOutOfSight(p.scenario, r.simulation)) {
          const PathFinder finder(p.true_mesh, p.scenario.MakePathOptions());
          const auto paths =
              finder.Find(p.scenario.source.track.At(0), p.scenario.robot.track.At(0));
          const double threshold = OdasReadOptions{}.energy_threshold;
          if (k == 0)
            arrivals[task] = {ClassifyArrivals(r.simulation, paths, threshold),
                              ClassifyArrivals(r.simulation, paths, 0.0)};
          if (onsets) onset_classes[task] = ClassifyOnsets(r.simulation, paths);
        }
      },
      [&](std::size_t done, std::size_t total) { progress.Update(done, total); });
  progress.Finish();
  for (std::size_t t = 0; t < tasks; ++t) {
    out.rows.insert(out.rows.end(), slots[t].begin(), slots[t].end());
    if (arrivals[t]) out.arrivals[prepared[t / options.seeds].scenario.name] = *arrivals[t];
    if (onset_classes[t])
      out.onsets[prepared[t / options.seeds].scenario.name].push_back(*onset_classes[t]);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string WriteSuite(const SuiteResults& results, const SuiteOptions& options,
                       const std::filesystem::path& dir) {
  std::map<GroupKey, Group> groups;
  for (const SuiteRow& r : results.rows) groups[KeyOf(r)].rows.push_back(&r);
  auto group = [&](const std::string& scenario, const std::string& preset,
                   const std::string& method, int N_d, bool nd_sweep = false) -> const Group* {
    const auto it = groups.find({scenario, preset, method, N_d, nd_sweep});
    return it == groups.end() ? nullptr : &it->second;
  };
  const int seeds = options.seeds;
  const int N_d = options.N_d;

  // paper_suite.md
  std::ostringstream md;
  md << "# diffloc paper suite\n\n"
     << "Generated by `diffloc bench` (the README's main command); do not edit by hand.\n"
     << "Every scenario over " << seeds << " seeds (a seed draws the clap timing, the waveform, "
     << "the tails, sensor and front-end\nnoise and the particle filter); localizer on the "
     << "scenario's reconstructed mesh. Each cell: the median over\nseeds of the mean L2 error "
     << "(m) over windows with an estimate, [interquartile range], and (k/n) when only k\nseeds "
     << "gave any estimate. Presets: paper = likelihood sum + convergence det (as published); "
     << "diffloc = product +\naxis (the defaults). RA-SSL: N_d = 0; DA-SSL: N_d = " << N_d
     << ". Improvement = median e_RA / median e_DA − 1.\n\n"
     << "| scenario | front end | paper RA-SSL | paper DA-SSL | diffloc RA-SSL | diffloc DA-SSL | "
        "improvement paper / diffloc | An et al. RA / DA (NLOS part) |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  auto improvement = [&](const std::string& s, const std::string& preset) {
    const Group* ra = group(s, preset, "RA-SSL", 0);
    const Group* da = group(s, preset, "DA-SSL", N_d);
    if (!ra || !da) return std::string("–");
    return FormatNumber(100 * (ra->Of(L2).median / da->Of(L2).median - 1), "%.0f %%");
  };
  for (const Scenario& s : results.scenarios) {
    md << "| " << s.name << " | " << FrontEndName(s.frontend);
    for (const std::string& preset : PresetNames())
      for (const auto& [method, nd] : {std::pair{"RA-SSL", 0}, std::pair{"DA-SSL", N_d}}) {
        const Group* g = group(s.name, preset, method, nd);
        md << " | " << (g ? ErrorCell(g->Of(L2), seeds) : "–");
      }
    md << " | " << improvement(s.name, "paper") << " / " << improvement(s.name, "diffloc");
    const auto paper = PaperNumbers().find(PaperCase(s.name));
    std::string cell = "–";
    if (paper != PaperNumbers().end()) {
      cell = FormatNumber(paper->second.ra) + " / " + FormatNumber(paper->second.da);
      if (std::isfinite(paper->second.ra_nlos))
        cell += " (" + FormatNumber(paper->second.ra_nlos) + " / " +
                FormatNumber(paper->second.da_nlos) + ")";
    }
    md << " | " << cell << " |\n";
  }
  md << "\nShare of active windows with an estimate (median over seeds):\n\n"
     << "| scenario | paper RA-SSL | paper DA-SSL | diffloc RA-SSL | diffloc DA-SSL |\n"
     << "|---|---|---|---|---|\n";
  for (const Scenario& s : results.scenarios) {
    md << "| " << s.name;
    for (const std::string& preset : PresetNames())
      for (const auto& [method, nd] : {std::pair{"RA-SSL", 0}, std::pair{"DA-SSL", N_d}}) {
        const Group* g = group(s.name, preset, method, nd);
        md << " | " << (g ? Pct(g->Of(Fraction).median) : "–");
      }
    md << " |\n";
  }
  md << "\nOut of line of sight only, for scenarios that are partly in view (median [IQR] of the "
        "mean L2 error over\nthe NLOS windows with an estimate):\n\n"
     << "| scenario | paper RA-SSL | paper DA-SSL | diffloc RA-SSL | diffloc DA-SSL |\n"
     << "|---|---|---|---|---|\n";
  for (const Scenario& s : results.scenarios) {
    const Group* any = group(s.name, "diffloc", "RA-SSL", 0);
    if (!any || any->rows.empty()) continue;
    const Score& sc = any->rows.front()->score;
    if (sc.nlos_windows == 0 || sc.nlos_windows == sc.active_windows) continue;
    md << "| " << s.name;
    for (const std::string& preset : PresetNames())
      for (const auto& [method, nd] : {std::pair{"RA-SSL", 0}, std::pair{"DA-SSL", N_d}}) {
        const Group* g = group(s.name, preset, method, nd);
        md << " | " << (g ? ErrorCell(g->Of(L2Nlos), seeds) : "–");
      }
    md << " |\n";
  }
  md << "\nRays per window with sound (DA-SSL, preset diffloc, N_d = " << N_d
     << ", median over seeds; the paper: 18 direct,\n26 reflection, 184 diffraction on its static "
        "clapping case):\n\n"
     << "| scenario | direct | reflection | diffraction |\n|---|---|---|---|\n";
  for (const Scenario& s : results.scenarios)
    if (const Group* g = group(s.name, "diffloc", "DA-SSL", N_d))
      md << "| " << s.name << " | " << FormatNumber(g->Of(Direct).median, "%.1f") << " | "
         << FormatNumber(g->Of(Reflection).median, "%.1f") << " | "
         << FormatNumber(g->Of(Diffraction).median, "%.1f") << " |\n";
  if (!results.arrivals.empty()) {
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
    for (const Scenario& s : results.scenarios) {
      const auto it = results.arrivals.find(s.name);
      if (it == results.arrivals.end()) continue;
      for (const auto& [e, a] :
           {std::pair{threshold, it->second.first}, {0.0, it->second.second}}) {
        auto pct = [](int k, int n) { return n > 0 ? Pct(static_cast<double>(k) / n) : "–"; };
        md << "| " << s.name << " | " << FrontEndName(s.frontend) << " | " << FormatNumber(e)
           << " | " << a.claps << " | " << pct(a.first_edge, a.claps) << " / "
           << pct(a.first_surface, a.claps) << " / " << pct(a.first_unexplained, a.claps) << " | "
           << pct(a.any_edge, a.claps) << " | " << pct(a.edge, a.directions) << " / "
           << pct(a.surface, a.directions) << " / " << pct(a.unexplained, a.directions) << " | "
           << FormatNumber(a.burst_energy_median) << " | " << FormatNumber(a.silent_energy_p99)
           << " |\n";
      }
    }
  }
  if (!results.onsets.empty()) {
    md << "\nThe onset front end (DESIGN §6.5), out of line of sight (static scenes, every seed): "
          "per onset, where its first\narrival points (the nearest path within 10°: via an edge, "
          "off a surface, neither; % of the onsets with\narrivals), how many arrivals and "
          "distinct true paths it yields, and the median error of the delays after\na first "
          "arrival that matched a path. Each cell: the median over seeds [interquartile range]; "
          "per seed:\npaper_suite_onsets_seeds.csv.\n\n"
       << "| scenario | seeds | onsets | with arrivals | first via an edge (%) | first off a "
          "surface (%) | first neither (%) | arrivals per onset | distinct paths | delay error "
          "median (ms) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Scenario& sc : results.scenarios) {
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
         << " | " << over_seeds([&](const OnsetClasses& c) {
              return share(c.first_surface, c.with_arrivals);
            })
         << " | " << over_seeds([&](const OnsetClasses& c) {
              return share(c.first_unexplained, c.with_arrivals);
            })
         << " | " << over_seeds([](const OnsetClasses& c) { return c.arrivals_mean; }, "%.1f")
         << " | " << over_seeds([](const OnsetClasses& c) { return c.distinct_paths_mean; }, "%.1f")
         << " | "
         << over_seeds([](const OnsetClasses& c) { return c.delay_error_median_ms; }, "%.2f")
         << " |\n";
    }
  }
  md << "\nPer-seed rows: paper_suite_seeds.csv. Timings are measured by Google Benchmark "
        "(`diffloc_microbench`,\nmicrobench.json, written by the same main command), not "
        "here.\n";

  // paper_suite.csv / .json: the aggregates.
  std::ostringstream csv;
  csv << "scenario,frontend,preset,method,N_d,seeds,seeds_with_estimate,median_l2_m,q25_l2_m,"
         "q75_l2_m,median_l2_nlos_m,q25_l2_nlos_m,q75_l2_nlos_m,median_fraction_estimated,"
         "median_direct_rays,median_reflection_rays,median_diffraction_rays\n";
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
  };
  for (const Scenario& s : results.scenarios)
    for (const std::string& preset : PresetNames())
      for (const auto& [method, nd] : {std::pair{"RA-SSL", 0}, std::pair{"DA-SSL", N_d}}) {
        const Group* g = group(s.name, preset, method, nd);
        if (!g) continue;
        const Spread l2 = g->Of(L2), nlos = g->Of(L2Nlos);
        char line[640];
        std::snprintf(line, sizeof line,
                      "%s,%s,%s,%s,%d,%zu,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f\n",
                      s.name.c_str(), FrontEndName(s.frontend), preset.c_str(), method, nd,
                      g->rows.size(), l2.n, l2.median, l2.q25, l2.q75, nlos.median, nlos.q25,
                      nlos.q75, g->Of(Fraction).median, g->Of(Direct).median,
                      g->Of(Reflection).median, g->Of(Diffraction).median);
        csv << line;
        json.push_back(
            {{"scenario", s.name},
             {"frontend", FrontEndName(s.frontend)},
             {"preset", preset},
             {"method", method},
             {"N_d", nd},
             {"seeds", g->rows.size()},
             {"seeds_with_estimate", l2.n},
             {"l2_m", {{"median", num(l2.median)}, {"q25", num(l2.q25)}, {"q75", num(l2.q75)}}},
             {"l2_nlos_m",
              {{"median", num(nlos.median)}, {"q25", num(nlos.q25)}, {"q75", num(nlos.q75)}}},
             {"fraction_estimated", num(g->Of(Fraction).median)},
             {"mean_rays",
              {{"direct", num(g->Of(Direct).median)},
               {"reflection", num(g->Of(Reflection).median)},
               {"diffraction", num(g->Of(Diffraction).median)}}}});
      }

  // paper_table.md: the paper's Table I with our rows beside it.
  std::ostringstream table;
  table << "# Table I of An et al. beside diffloc\n\n"
        << "Generated by `diffloc bench`; do not edit by hand. Average L2 error (m). The paper's "
           "rows are its Table I;\nours are medians over "
        << seeds << " seeds of each seed's mean error over the windows with an estimate\n"
        << "[interquartile range], for each front end and preset. Improvement = e_RA / e_DA − 1 "
           "(of the medians).\n\n"
        << "| case | rows | RA-SSL | DA-SSL | improvement |\n|---|---|---|---|---|\n";
  struct Case {
    const char* title;
    const char* base;
    bool nlos;
  };
  for (const Case& c : {Case{"static clap, NLOS", "static-clap-nlos", false},
                        Case{"static speech, NLOS", "static-speech-nlos", false},
                        Case{"moving clap", "moving-clap", false},
                        Case{"moving clap, NLOS part", "moving-clap", true}}) {
    const PaperRow& p = PaperNumbers().at(c.base);
    const double pra = c.nlos ? p.ra_nlos : p.ra, pda = c.nlos ? p.da_nlos : p.da;
    table << "| " << c.title << " | An et al. | " << FormatNumber(pra) << " | " << FormatNumber(pda)
          << " | " << FormatNumber(100 * (pra / pda - 1), "%.0f %%") << " |\n";
    for (const Scenario& s : results.scenarios) {
      if (PaperCase(s.name) != c.base) continue;
      for (const std::string& preset : PresetNames()) {
        const Group* ra = group(s.name, preset, "RA-SSL", 0);
        const Group* da = group(s.name, preset, "DA-SSL", N_d);
        if (!ra || !da) continue;
        const Spread sra = ra->Of(c.nlos ? L2Nlos : L2), sda = da->Of(c.nlos ? L2Nlos : L2);
        table << "| | " << s.name << " (" << FrontEndName(s.frontend) << "), " << preset << " | "
              << ErrorCell(sra, seeds) << " | " << ErrorCell(sda, seeds) << " | "
              << FormatNumber(100 * (sra.median / sda.median - 1), "%.0f %%") << " |\n";
      }
    }
  }

  // nd_sweep.md / .csv / _timing.csv: the paper's Fig. 7.
  std::ostringstream nd_md, nd_csv, nd_timing;
  nd_md << "# N_d sweep (the paper's Fig. 7)\n\n"
        << "Generated by `diffloc bench`; do not edit by hand. Median [IQR] over " << seeds
        << " seeds of the mean L2 error (m)\nover windows with an estimate, for N_d = 0 (RA-SSL) "
           "… "
        << options.nd_sweep_max
        << ". Per-window trace and filter times: nd_sweep_timing.csv\n(measured while the suite "
           "ran on every core: they vary between runs).\n\n";
  nd_csv << "scenario,preset,N_d,seeds,seeds_with_estimate,median_l2_m,q25_l2_m,q75_l2_m,"
            "median_fraction_estimated,median_diffraction_rays\n";
  nd_timing << "scenario,preset,N_d,median_trace_ms,median_filter_ms\n";
  std::vector<std::string> swept;
  for (const Scenario& s : results.scenarios)
    for (const std::string& name : options.nd_sweep_scenarios)
      if (s.name == name) swept.push_back(name);
  if (!swept.empty()) {
    nd_md << "| N_d";
    for (const std::string& s : swept)
      for (const std::string& preset : PresetNames()) nd_md << " | " << s << " " << preset;
    nd_md << " |\n|---";
    for (std::size_t k = 0; k < swept.size() * PresetNames().size(); ++k) nd_md << "|---";
    nd_md << "|\n";
    for (int nd = 0; nd <= options.nd_sweep_max; ++nd) {
      nd_md << "| " << nd;
      for (const std::string& s : swept)
        for (const std::string& preset : PresetNames()) {
          const Group* g = group(s, preset, nd == 0 ? "RA-SSL" : "DA-SSL", nd, true);
          nd_md << " | " << (g ? ErrorCell(g->Of(L2), seeds) : "–");
        }
      nd_md << " |\n";
    }
    for (const std::string& s : swept)
      for (const std::string& preset : PresetNames())
        for (int nd = 0; nd <= options.nd_sweep_max; ++nd) {
          const Group* g = group(s, preset, nd == 0 ? "RA-SSL" : "DA-SSL", nd, true);
          if (!g) continue;
          const Spread l2 = g->Of(L2);
          char line[400];
          std::snprintf(line, sizeof line, "%s,%s,%d,%zu,%d,%.4f,%.4f,%.4f,%.4f,%.2f\n", s.c_str(),
                        preset.c_str(), nd, g->rows.size(), l2.n, l2.median, l2.q25, l2.q75,
                        g->Of(Fraction).median, g->Of(Diffraction).median);
          nd_csv << line;
          std::snprintf(line, sizeof line, "%s,%s,%d,%.4f,%.4f\n", s.c_str(), preset.c_str(), nd,
                        g->Of(TraceMs).median, g->Of(FilterMs).median);
          nd_timing << line;
        }
  }

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create folder: " + ec.message());
  WriteFileAtomically(dir / "paper_suite.md", md.str());
  WriteFileAtomically(dir / "paper_suite.csv", csv.str());
  WriteFileAtomically(dir / "paper_suite.json", json.dump(2) + "\n");
  WriteFileAtomically(dir / "paper_suite_seeds.csv", RowsCsv(results.rows, false));
  WriteFileAtomically(dir / "paper_suite_onsets_seeds.csv", OnsetsCsv(results));
  WriteFileAtomically(dir / "paper_table.md", table.str());
  if (!swept.empty()) {
    WriteFileAtomically(dir / "nd_sweep.md", nd_md.str());
    WriteFileAtomically(dir / "nd_sweep.csv", nd_csv.str());
    WriteFileAtomically(dir / "nd_sweep_seeds.csv", RowsCsv(results.rows, true));
    WriteFileAtomically(dir / "nd_sweep_timing.csv", nd_timing.str());
  }
  return md.str();
}

}  // namespace diffloc
