#include "bench/eval/sweep.h"
#include "core/text_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bench/eval/experiment.h"
#include "bench/eval/run_metrics.h"
#include "bench/eval/seed_runner.h"
#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/statistics.h"
#include "scenarios/localizer_params.h"
#include "scenarios/scenario_grid.h"

namespace diffloc {
namespace {

using Combo = std::vector<std::string>;  // one value per parameter of a kind, in spec order

// The cartesian product of the values of `params`, first parameter slowest.
std::vector<Combo> Cartesian(const std::vector<const SweepParam*>& params) {
  std::vector<Combo> out{{}};
  for (const SweepParam* p : params) {
    std::vector<Combo> next;
    for (const Combo& c : out)
      for (const std::string& v : p->values) {
        Combo e = c;
        e.push_back(v);
        next.push_back(std::move(e));
      }
    out = std::move(next);
  }
  return out;
}

// The scenario with `keys` (dotted paths) set to `values` in its resolved YAML, parsed again so
// that every value is checked as in a scenario file.
Scenario WithScenarioKeys(const Scenario& base, const std::vector<const SweepParam*>& keys,
                          const Combo& values) {
  if (keys.empty()) return base;
  // The front-end axis first (the grid's, scenarios/scenario_grid.h), so that the other keys
  // reach the front end it names.
  Scenario heard = base;
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k]->key == kFrontEndAxis) heard = HearThrough(heard, values[k]);
  YAML::Node root = YAML::Load(ScenarioToYaml(heard));
  std::string origin = "sweep " + base.name;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string& key = keys[k]->key;
    origin += " " + key + "=" + values[k];
    if (key == kFrontEndAxis) continue;
    const std::vector<std::string> parts = SplitFields(key, '.');
    for (const std::string& part : parts)
      if (part.empty()) throw InputError("--param " + key + ": empty part in the key");
    YAML::Node node = root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = node[parts[i]];
      if (child && !child.IsMap() && !child.IsNull())
        throw InputError("--param " + key + ": '" + parts[i] +
                         "' holds a value, not a mapping, in scenario " + base.name);
      node.reset(child);
    }
    node[parts.back()] = YAML::Load(values[k]);
  }
  YAML::Emitter out;
  out << root;
  const std::filesystem::path dir = base.file.string().starts_with("builtin:")
                                        ? std::filesystem::path()
                                        : base.file.parent_path();
  Scenario s = ParseScenario(out.c_str(), origin, dir);
  s.name = base.name;
  return s;
}

// Localizer options for one combination of the localizer keys (a preset among them is applied
// first, as in a parameter file).
Method MethodBase(const SweepSpec& spec, const std::vector<const SweepParam*>& keys,
                  const Combo& values) {
  LocalizerOptions options = PresetOptions(PresetFromName(spec.preset, "--preset"));
  OdasReadOptions odas;
  std::string text, preset = spec.preset;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    text += keys[k]->key + ": " + values[k] + "\n";
    if (keys[k]->key == "preset") preset = values[k];
  }
  ParseLocalizerParams(text, "sweep --param", &options, &odas);
  Method m{"", preset, options, odas.energy_threshold, true};
  for (const SweepParam* key : keys) m.scene_speed_of_sound &= key->key != "speed_of_sound";
  return m;
}

std::string Sanitize(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_' ||
            c == '=')
               ? c
               : '_';
  return out;
}

// The grid: groups (scenario × scenario combo × seed) of cells (× localizer combo).
struct Grid {
  std::vector<const SweepParam*> scenario_keys, localizer_keys;
  std::vector<Combo> scenario_combos, localizer_combos;
  std::vector<Scenario> bases;  // one per spec scenario

  struct Cell {
    std::size_t scenario, scenario_combo, localizer_combo;
    int seed_index;
    std::string file;  // cells/<name>.csv
  };
  std::size_t GroupCount(int seeds) const { return bases.size() * scenario_combos.size() * seeds; }
  // Cells in canonical order: scenario, scenario combo, localizer combo, seed.
  std::vector<Cell> Cells(const SweepSpec& spec) const {
    std::vector<Cell> cells;
    for (std::size_t s = 0; s < bases.size(); ++s)
      for (std::size_t sc = 0; sc < scenario_combos.size(); ++sc)
        for (std::size_t lc = 0; lc < localizer_combos.size(); ++lc)
          for (int k = 0; k < spec.seeds; ++k)
            cells.push_back({s, sc, lc, k, Name(spec, s, sc, lc, k)});
    return cells;
  }
  std::string Name(const SweepSpec& spec, std::size_t s, std::size_t sc, std::size_t lc,
                   int k) const {
    std::string name = bases[s].name;
    std::size_t i = 0, j = 0;
    for (const SweepParam& p : spec.params) {
      const std::string& v = p.localizer ? localizer_combos[lc][j++] : scenario_combos[sc][i++];
      name += "__" + p.key + "=" + v;
    }
    return Sanitize(name + "__seed=" + std::to_string(bases[s].seed + k)) + ".csv";
  }
  // The parameter values of a cell in spec order.
  std::vector<std::string> Values(const SweepSpec& spec, const Cell& c) const {
    std::vector<std::string> v;
    std::size_t i = 0, j = 0;
    for (const SweepParam& p : spec.params)
      v.push_back(p.localizer ? localizer_combos[c.localizer_combo][j++]
                              : scenario_combos[c.scenario_combo][i++]);
    return v;
  }
};

Grid MakeGrid(const SweepSpec& spec) {
  Grid g;
  for (const SweepParam& p : spec.params)
    (p.localizer ? g.localizer_keys : g.scenario_keys).push_back(&p);
  g.scenario_combos = Cartesian(g.scenario_keys);
  g.localizer_combos = Cartesian(g.localizer_keys);
  for (const std::string& name : spec.scenarios) g.bases.push_back(LoadScenario(name));
  return g;
}

std::string Header(const SweepSpec& spec) {
  std::string h = "scenario";
  for (const SweepParam& p : spec.params) h += "," + p.key;
  return h + ",seed," + MetricsCsvHeader();
}

// sweep.csv (the cells' rows in canonical order) and sweep.md (median [IQR] over seeds).
void WriteTables(const SweepSpec& spec, const Grid& grid,
                 const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out) {
  std::string csv = Header(spec) + "\n";
  struct Agg {
    std::vector<double> cutoff, l2, fraction;
    std::vector<std::vector<double>> per_source;  // [source][seed], with several sources
  };
  bool several = false;
  std::vector<std::string> order;  // "scenario | values | method" in first-seen order
  std::map<std::string, Agg> aggs;
  std::vector<std::string> missing;
  for (const Grid::Cell& c : grid.Cells(spec)) {
    std::filesystem::path file;
    for (const auto& d : dirs)
      if (std::filesystem::exists(d / "cells" / c.file)) {
        file = d / "cells" / c.file;
        break;
      }
    if (file.empty()) {
      missing.push_back(c.file);
      continue;
    }
    const CsvTable table = ReadCsvFile(file, {Header(spec)});
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
      const std::vector<std::string>& f = table.rows[row];
      std::string line;
      for (const std::string& field : f) line += (line.empty() ? "" : ",") + field;
      csv += line + "\n";
      const RunMetrics m = MetricsFromCsvRow(table, row);
      std::string key = f[0];
      for (std::size_t i = 1; i <= spec.params.size(); ++i) key += " | " + f[i];
      key += " | " + m.method + " (N_d = " + std::to_string(m.N_d) + ")";
      if (!aggs.count(key)) order.push_back(key);
      aggs[key].cutoff.push_back(m.score.cutoff_error_m);
      aggs[key].l2.push_back(m.score.mean_l2_m);
      aggs[key].fraction.push_back(m.score.fraction_estimated);
      const std::vector<Score::PerSource>& per = m.score.per_source;
      if (per.size() > 1) {
        several = true;
        aggs[key].per_source.resize(std::max(aggs[key].per_source.size(), per.size()));
        for (std::size_t k = 0; k < per.size(); ++k)
          if (per[k].active_windows > 0) aggs[key].per_source[k].push_back(per[k].cutoff_error_m);
      }
    }
  }
  if (!missing.empty())
    throw InputError(std::to_string(missing.size()) + " cell(s) missing, e.g. " + missing.front() +
                     ": run the remaining shards (or rerun the sweep) before merging");
  std::ostringstream md;
  md << "# diffloc sweep\n\nGenerated by `diffloc sweep`; do not edit by hand. Preset "
     << spec.preset << ", " << spec.seeds
     << " seeds per cell. Each error: median [IQR] over seeds. cut-off: the cut-off error (m, "
        "c = "
     << FormatNumber(spec.cutoff_m)
     << " m; a window with sound but no estimate counts c); error: the mean L2 error (m) over "
        "windows with an estimate, (k/n) when only k seeds gave one; estimated: median share of "
        "active windows with an estimate."
     << (several ? " With several sources the cut-off error is the windows' OSPA (order 1, c), "
                   "and 'per source' each source's cut-off error after the windows' optimal "
                   "assignment (median [IQR] over seeds, sources in scenario order)."
                 : "")
     << "\n\n| scenario";
  for (const SweepParam& p : spec.params) md << " | " << p.key;
  md << " | method | cut-off | error | estimated |" << (several ? " per source |" : "") << "\n|---";
  for (std::size_t i = 0; i < spec.params.size(); ++i) md << "|---";
  md << "|---|---|---|---|" << (several ? "---|" : "") << "\n";
  auto cell = [](const std::vector<double>& v) {
    const Spread s = SpreadOf(v);
    std::string text = FormatSpread(s);
    if (s.n > 0 && s.n < static_cast<int>(v.size()))
      text += " (" + std::to_string(s.n) + "/" + std::to_string(v.size()) + ")";
    return text;
  };
  for (const std::string& key : order) {
    const Agg& a = aggs[key];
    md << "| " << key << " | " << cell(a.cutoff) << " | " << cell(a.l2) << " | "
       << FormatNumber(100 * SpreadOf(a.fraction).median, "%.0f %%") << " |";
    if (several) {
      std::string per;
      for (const std::vector<double>& e : a.per_source)
        per += (per.empty() ? "" : " / ") + FormatSpread(SpreadOf(e));
      md << " " << (per.empty() ? "–" : per) << " |";
    }
    md << "\n";
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError(out.string() + ": cannot create folder: " + ec.message());
  WriteFileAtomically(out / "sweep.json", spec.ToJson());
  WriteFileAtomically(out / "sweep.csv", csv);
  WriteFileAtomically(out / "sweep.md", md.str());
}

SweepSpec SpecFromJson(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": no such file (not a sweep folder)");
  try {
    const auto j = nlohmann::json::parse(ReadTextFile(path));
    SweepSpec s;
    s.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    for (const auto& p : j.at("params"))
      s.params.push_back({p.at("key").get<std::string>(),
                          p.at("values").get<std::vector<std::string>>(),
                          p.at("localizer").get<bool>()});
    s.seeds = j.at("seeds").get<int>();
    s.preset = j.at("preset").get<std::string>();
    s.N_d = j.at("N_d").get<int>();
    s.cutoff_m = j.at("cutoff_m").get<double>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not a sweep description: " + e.what());
  }
}

}  // namespace

SweepParam ParseSweepParam(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--param '" + text + "': expected key=v1,v2,…");
  SweepParam p;
  p.key = text.substr(0, eq);
  for (const std::string& v : SplitFields(text.substr(eq + 1))) {
    if (v.empty()) throw InputError("--param '" + text + "': empty value");
    p.values.push_back(v);
  }
  const auto& names = LocalizerParamNames();
  p.localizer = std::find(names.begin(), names.end(), p.key) != names.end();
  if (p.key == "seed")
    throw InputError("--param seed: the seeds are the sweep's own axis (--seeds N)");
  // Anything else is a scenario key, checked when the scenario is parsed with it.
  return p;
}

void ParseShard(const std::string& text, int* index, int* count) {
  const auto slash = text.find('/');
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument(text);
    *index = std::stoi(text.substr(0, slash), &a);
    *count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument(text);
  } catch (const std::logic_error&) {
    throw InputError("--shard '" + text + "': expected i/N");
  }
  if (*count < 1 || *index < 0 || *index >= *count)
    throw InputError("--shard " + text + ": needs 0 <= i < N");
}

std::string SweepSpec::ToJson() const {
  nlohmann::ordered_json j;
  j["scenarios"] = scenarios;
  j["params"] = nlohmann::ordered_json::array();
  for (const SweepParam& p : params)
    j["params"].push_back({{"key", p.key}, {"values", p.values}, {"localizer", p.localizer}});
  j["seeds"] = seeds;
  j["preset"] = preset;
  j["N_d"] = N_d;
  j["cutoff_m"] = cutoff_m;
  return j.dump(2) + "\n";
}

SweepSummary RunSweep(const SweepSpec& spec, const SweepRunOptions& options,
                      const std::filesystem::path& dir, std::ostream& progress_out) {
  if (spec.scenarios.empty()) throw InputError("sweep: no scenario given");
  if (spec.seeds < 1) throw InputError("--seeds must be at least 1");
  std::set<std::string> keys;
  for (const SweepParam& p : spec.params)
    if (!keys.insert(p.key).second) throw InputError("--param " + p.key + ": given twice");
  const Grid grid = MakeGrid(spec);
  // Every combination is checked before anything runs: a bad value fails now, not in hour three.
  std::vector<std::vector<Scenario>> scenarios(grid.bases.size());
  for (std::size_t s = 0; s < grid.bases.size(); ++s)
    for (const Combo& c : grid.scenario_combos)
      scenarios[s].push_back(WithScenarioKeys(grid.bases[s], grid.scenario_keys, c));
  std::vector<Method> bases;
  for (const Combo& c : grid.localizer_combos)
    bases.push_back(MethodBase(spec, grid.localizer_keys, c));
  const bool N_d_swept = keys.count("N_d") > 0;

  std::error_code ec;
  std::filesystem::create_directories(dir / "cells", ec);
  if (ec) throw InputError(dir.string() + ": cannot create folder: " + ec.message());
  const std::filesystem::path json = dir / "sweep.json";
  if (std::filesystem::exists(json) && ReadTextFile(json) != spec.ToJson())
    throw InputError(json.string() + ": the folder holds another sweep; give a new --out");
  WriteFileAtomically(json, spec.ToJson());
  // A run killed hard (SIGKILL, power) may leave a cell's temporary file (*.csv.tmpN): it is
  // never read, and not removed here, for shards may share the folder and be writing theirs.

  // This shard's groups (scenario × scenario combo × seed): one simulation each, then every
  // localizer combination on it.
  const std::vector<Grid::Cell> cells = grid.Cells(spec);
  std::vector<std::vector<const Grid::Cell*>> groups;
  std::map<std::tuple<std::size_t, std::size_t, int>, std::size_t> group_of;
  SweepSummary summary;
  for (const Grid::Cell& c : cells) {
    const auto key = std::make_tuple(c.scenario, c.scenario_combo, c.seed_index);
    auto it = group_of.find(key);
    if (it == group_of.end()) it = group_of.emplace(key, group_of.size()).first;
    if (static_cast<int>(it->second % options.shard_count) != options.shard_index) continue;
    ++summary.cells;
    if (std::filesystem::exists(dir / "cells" / c.file)) {
      ++summary.skipped;
      continue;
    }
    if (groups.size() <= it->second) groups.resize(it->second + 1);
    groups[it->second].push_back(&c);
  }
  groups.erase(
      std::remove_if(groups.begin(), groups.end(), [](const auto& g) { return g.empty(); }),
      groups.end());
  std::map<std::pair<std::size_t, std::size_t>, PreparedScenario> prepared;
  for (const auto& g : groups) {
    const auto key = std::make_pair(g.front()->scenario, g.front()->scenario_combo);
    if (!prepared.count(key))
      prepared.emplace(key, PrepareScenario(scenarios[key.first][key.second]));
  }
  // One task per group: its seed, and every cell's methods (RA-SSL and DA-SSL unless N_d is
  // swept); cell_of maps a task's method to its cell in the group.
  std::vector<SeedTask> tasks;
  std::vector<std::vector<std::size_t>> cell_of;
  for (const auto& group : groups) {
    const PreparedScenario& p =
        prepared.at({group.front()->scenario, group.front()->scenario_combo});
    SeedTask& task =
        tasks.emplace_back(SeedTask{&p, p.scenario.seed + group.front()->seed_index, {}});
    std::vector<std::size_t>& cells_of_methods = cell_of.emplace_back();
    for (std::size_t i = 0; i < group.size(); ++i) {
      const Method& base = bases[group[i]->localizer_combo];
      const std::vector<int> nds =
          N_d_swept ? std::vector<int>{base.options.tracer.N_d} : std::vector<int>{0, spec.N_d};
      for (int nd : nds) {
        Method m = MakeMethod(base.preset, base.options, nd);
        m.energy_threshold = base.energy_threshold;
        m.scene_speed_of_sound = base.scene_speed_of_sound;
        task.methods.push_back(m);
        cells_of_methods.push_back(i);
      }
    }
  }
  const SeedRunOptions runner{options.jobs, spec.cutoff_m, "diffloc sweep", options.progress};
  RunSeedTasks(tasks, runner, progress_out, [&](std::size_t gi, const ExperimentResult& r) {
    const auto& group = groups[gi];
    std::vector<std::string> texts(group.size(), Header(spec) + "\n");
    for (std::size_t m = 0; m < r.runs.size(); ++m) {
      const Grid::Cell& c = *group[cell_of[gi][m]];
      std::string line = grid.bases[c.scenario].name;
      for (const std::string& v : grid.Values(spec, c)) line += "," + v;
      texts[cell_of[gi][m]] += line + "," + std::to_string(tasks[gi].seed) + "," +
                               MetricsCsvRow(MetricsOf(r.runs[m])) + "\n";
    }
    for (std::size_t i = 0; i < group.size(); ++i)
      WriteFileAtomically(dir / "cells" / group[i]->file, texts[i]);
  });
  summary.ran = summary.cells - summary.skipped;
  summary.complete = std::all_of(cells.begin(), cells.end(), [&](const Grid::Cell& c) {
    return std::filesystem::exists(dir / "cells" / c.file);
  });
  if (summary.complete) WriteTables(spec, grid, {dir}, dir);
  return summary;
}

void MergeSweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out) {
  if (dirs.empty()) throw InputError("sweep --merge: no folder given");
  const SweepSpec spec = SpecFromJson(dirs.front() / "sweep.json");
  for (const auto& d : dirs)
    if (ReadTextFile(d / "sweep.json") != spec.ToJson())
      throw InputError((d / "sweep.json").string() + ": a different sweep from " +
                       (dirs.front() / "sweep.json").string());
  WriteTables(spec, MakeGrid(spec), dirs, out);
}

}  // namespace diffloc
