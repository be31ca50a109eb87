// `diffloc simulate SCENARIO --out DIR`: what the robot's array would hear (DESIGN §6, §9).
#include <chrono>
#include <cstdio>
#include <memory>

#include "bench/cli/command.h"
#include "bench/eval/arrival_classification.h"
#include "core/string_format.h"
#include "scenarios/simulation.h"

namespace diffloc {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string out;
};

int RunSimulate(const SimulateArgs& args, CommandIo io) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = LoadScenario(args.scenario);
  const Mesh true_mesh = TrueMesh(scenario);
  const Mesh localizer_mesh = LocalizerMesh(scenario);
  const SimulationResult result = Simulate(scenario, true_mesh);
  WriteSimulation(result, scenario, localizer_mesh, args.out);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t active = 0, los = 0, directions = 0;
  for (const TruthSample& s : result.truth) {
    active += s.active;
    los += s.active && s.los;
  }
  for (const OdasFrame& f : result.observed.hops) directions += f.sources.size();
  io.out << "scenario " << scenario.name << ": " << result.observed.hops.size() << " hops ("
         << active << " active, " << los << " of them in line of sight), " << directions
         << " directions, " << result.path_computations << " path computations ("
         << result.paths_last << " paths at the last), " << seconds << " s\n";
  if (!result.recording.audio.empty()) {
    std::string line = StringPrintf(
        "%s front end on the audio: %zu microphones at %.0f Hz, SNR %.1f dB over the active "
        "samples, T60 (Eyring) %.2f s at 500 Hz / %.2f s at 2 kHz; synthesis %.2f s, "
        "%s %.2f s\n",
        scenario.frontend.c_str(), result.recording.audio.size(), result.recording.sample_rate_hz,
        result.recording.snr_db, result.recording.room.t60_s[3], result.recording.room.t60_s[5],
        result.synthesis_s, scenario.frontend.c_str(), result.hearing_s);
    io.out << line;
  }
  if ((scenario.frontend == "onset")) {
    std::size_t arrivals = 0;
    for (const Onset& o : result.observed.onsets) arrivals += o.arrivals.size();
    io.out << "onset front end: " << result.observed.onsets.size() << " onsets, " << arrivals
           << " arrivals\n";
    if (scenario.sources.size() == 1 && scenario.sources.front().track.IsStatic() &&
        scenario.robot.track.IsStatic()) {
      const PathFinder finder(true_mesh, scenario.MakePathOptions());
      const OnsetClasses c = ClassifyOnsets(
          result, finder.Find(scenario.sources.front().track.At(0), scenario.robot.track.At(0)));
      std::string line = StringPrintf(
          "onsets' first arrival (within 10 deg of a true path): %d via an edge, %d off "
          "a surface, %d neither, of %d with arrivals; %.2f distinct paths and %.2f "
          "arrivals per onset; delay error median %.2f ms\n",
          c.first_edge, c.first_surface, c.first_unexplained, c.with_arrivals,
          c.distinct_paths_mean, c.arrivals_mean, c.delay_error_median_ms);
      io.out << line;
    }
  }
  io.out << "wrote observations.json, poses.txt, truth.csv, localizer_mesh.ply, scenario.yaml"
         << (result.recording.audio.empty() ? "" : ", audio.wav") << " in " << args.out << "\n";
  return 0;
}

}  // namespace

void AddSimulateCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<SimulateArgs>(sub, io, action, RunSimulate);
  sub->add_option("scenario", args->scenario, "Built-in scenario name or YAML file")->required();
  sub->add_option("--out", args->out, "Output folder")->required();
}

}  // namespace diffloc
