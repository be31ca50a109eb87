#include "bench/eval/error_time_figure.h"

#include <algorithm>
#include <cmath>

#include "bench/eval/experiment.h"
#include "bench/eval/scoring.h"
#include "core/error.h"
#include "scenarios/localizer_preset.h"
#include "render/plot.h"

namespace diffloc {
namespace {

// One labelled run's estimates, for the error-time figure.
struct LabelledEstimates {
  std::string label;
  const std::vector<WindowEstimate>* estimates;
};

// The truth split per source once (one entry for a lone source), so that an estimate's error is
// to the nearest source without copying the truth per window.
std::vector<std::vector<TruthSample>> TruthPerSource(const std::vector<TruthSample>& truth) {
  const int sources = TruthSourceCount(truth);
  if (sources <= 1) return {truth};
  std::vector<std::vector<TruthSample>> per;
  for (int k = 0; k < sources; ++k) {
    std::vector<TruthSample> of = TruthOfSource(truth, k);
    if (!of.empty()) per.push_back(std::move(of));
  }
  return per;
}

// An estimate's L2 error: to the true source, or with several sources to the nearest of them.
double NearestSourceError(const std::vector<std::vector<TruthSample>>& per_source,
                          const WindowEstimate& e) {
  double best = INFINITY;
  for (const std::vector<TruthSample>& of : per_source)
    best = std::min(best, (e.position - NearestTruth(of, e.t).source).norm());
  return best;
}

// Each run's L2 error per window of length W against time, windows mostly out of line of sight
// shaded, windows without sound marked; `duration_s` ends the x axis.
render::PlotSpec ErrorTimeSpec(const std::vector<TruthSample>& truth,
                               const std::vector<LabelledEstimates>& runs, double W,
                               double duration_s) {
  render::PlotSpec spec;
  spec.x_label = "time (s)";
  spec.y_label = "L2 error (m)";
  // Per window: active (any sample), out of line of sight (most samples), contiguous NLOS
  // windows merged into one band.
  std::size_t windows = static_cast<std::size_t>(std::ceil(duration_s / W - 1e-9));
  for (const LabelledEstimates& run : runs) windows = std::max(windows, run.estimates->size());
  std::vector<bool> active(windows, false);
  std::vector<int> nlos(windows, 0), count(windows, 0);
  for (const TruthSample& s : truth) {
    const std::size_t k = static_cast<std::size_t>(s.t / W);
    if (k >= windows) continue;
    active[k] = active[k] || s.active;
    ++count[k];
    nlos[k] += !s.los;
  }
  render::Series silent{
      "silent window", {}, {}, {}, {}, render::palette::kGrey, render::SeriesStyle::kMarkers};
  silent.marker_px = 2.5;
  for (std::size_t k = 0; k < windows; ++k) {
    if (2 * nlos[k] > count[k]) {
      if (!spec.bands.empty() && std::abs(spec.bands.back().x1 - k * W) < 1e-9)
        spec.bands.back().x1 = (k + 1) * W;
      else
        spec.bands.push_back({k * W, (k + 1) * W, {{226, 226, 240}, 1.0}});
    }
    if (!active[k]) {
      silent.x.push_back((k + 0.5) * W);
      silent.y.push_back(0.0);
    }
  }
  spec.band_label = "out of line of sight";
  const std::vector<std::vector<TruthSample>> per_source = TruthPerSource(truth);
  int colour = 0;
  for (const LabelledEstimates& run : runs) {
    render::Series s;
    s.label = run.label;
    s.colour = render::palette::Series(colour++);
    s.style = render::SeriesStyle::kLineAndMarkers;
    s.width_px = 2.0;
    s.marker_px = 4;
    s.connect_gaps = true;
    for (const WindowEstimate& e : *run.estimates) {
      s.x.push_back(e.t);
      const std::size_t k = static_cast<std::size_t>(e.t / W);
      const bool scored = e.converged && k < windows && active[k] && !truth.empty();
      s.y.push_back(scored ? NearestSourceError(per_source, e) : NAN);
    }
    spec.series.push_back(std::move(s));
  }
  spec.series.push_back(silent);
  spec.x_range = std::pair{0.0, duration_s};
  return spec;
}

}  // namespace

// Each method's L2 error per window against time on one seed of a scenario.
render::Image ErrorTimeFigure(const FigureRequest& r) {
  Scenario scenario = LoadScenario(r.scenario);
  if (r.seed) scenario.seed = r.seed;
  const PreparedScenario prepared = PrepareScenario(scenario);
  std::vector<Method> methods;
  for (const char* preset : {"paper", "diffloc"})
    for (int N_d : {0, 5})
      methods.push_back(MakeMethod(preset, PresetOptions(*ParsePreset(preset)), N_d));
  const ExperimentResult run = RunSeed(prepared, scenario.seed, methods);
  std::vector<LabelledEstimates> runs;
  for (const MethodRun& m : run.runs) runs.push_back({m.preset + " " + m.method, &m.estimates});
  render::PlotSpec spec = ErrorTimeSpec(run.simulation.truth, runs,
                                        methods.front().options.window_s, scenario.duration_s);
  spec.title =
      "L2 error per window — " + scenario.name + " (seed " + std::to_string(scenario.seed) + ")";
  return render::RenderPlot(spec, r.width, r.height, render::Font());
}

// The error-time figure of a user's estimates against their truth.
render::Image OwnErrorTimeFigure(const FigureRequest& r) {
  const OwnData& own = *r.own;
  if (!own.estimates || !own.truth)
    throw InputError("render error-time: needs --estimates FILE and --truth FILE (or --scenario)");
  const std::vector<WindowEstimate>& estimates = *own.estimates;
  const std::vector<TruthSample>& truth = *own.truth;
  if (truth.empty()) throw InputError("render error-time: the --truth file has no rows");
  // The windows' length from the estimates' centres (one row: the localizer's default).
  const double W =
      estimates.size() > 1 ? estimates[1].t - estimates[0].t : LocalizerOptions().window_s;
  double end = truth.back().t;
  if (!estimates.empty()) end = std::max(end, estimates.back().t + 0.5 * W);
  render::PlotSpec spec = ErrorTimeSpec(truth, {{"estimates", &estimates}}, W, end);
  spec.title = "L2 error per window — " + own.name;
  return render::RenderPlot(spec, r.width, r.height, render::Font());
}

}  // namespace diffloc
