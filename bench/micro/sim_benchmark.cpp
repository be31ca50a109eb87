// Google Benchmark: the forward simulator (reported, never asserted).
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "core/propagation_paths.h"
#include "scenarios/room_builder.h"
#include "scenarios/scenario.h"
#include "scenarios/simulation.h"
#include "sim/impulse_response.h"
#include "sim/onset_front_end.h"
#include "sim/room_acoustics.h"
#include "sim/short_time_energy.h"
#include "sim/srp_phat.h"

namespace diffloc {
namespace {

void BM_PathsPaperRoomOrder3(benchmark::State& state) {
  const PathFinder finder(BuildRoomMesh(PaperRoom()));
  std::size_t count = 0;
  for (auto _ : state) {
    const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
    count = paths.size();
    benchmark::DoNotOptimize(paths.data());
  }
  state.counters["paths"] = static_cast<double>(count);
}
BENCHMARK(BM_PathsPaperRoomOrder3)->Unit(benchmark::kMillisecond);

void BM_SimulateMovingClap(benchmark::State& state) {
  const Scenario scenario = LoadScenario("moving-clap");
  const Mesh mesh = TrueMesh(scenario);
  for (auto _ : state) benchmark::DoNotOptimize(Simulate(scenario, mesh).observed.hops.size());
}
BENCHMARK(BM_SimulateMovingClap)->Unit(benchmark::kSecond)->Iterations(1);

// The signal-level front end on the paper's 70 s moving case, in its two halves: synthesis
// (paths every 50 ms of sound, impulse responses with the diffuse tail, convolution, noise) and
// SRP-PHAT over every 8 ms hop. One core.
void BM_SynthesizeMovingClap(benchmark::State& state) {
  const Scenario scenario = LoadScenario("moving-clap-srp");
  const Mesh mesh = TrueMesh(scenario);
  std::size_t computations = 0;
  for (auto _ : state) {
    const ArrayRecording rec = SynthesizeRecording(scenario, mesh);
    computations = rec.path_computations;
    benchmark::DoNotOptimize(rec.audio.data());
  }
  state.counters["impulse_responses"] = static_cast<double>(computations);
}
BENCHMARK(BM_SynthesizeMovingClap)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SrpPhatMovingClap(benchmark::State& state) {
  const Scenario scenario = LoadScenario("moving-clap-srp");
  const ArrayRecording rec = SynthesizeRecording(scenario, TrueMesh(scenario));
  SrpPhat srp(scenario.signal.array, rec.sample_rate_hz, scenario.signal.srp);
  std::size_t hops = 0;
  for (auto _ : state) {
    const auto frames = srp.Process(rec.audio);
    hops = frames.size();
    benchmark::DoNotOptimize(frames.data());
  }
  state.counters["hops"] = static_cast<double>(hops);
}
BENCHMARK(BM_SrpPhatMovingClap)->Unit(benchmark::kSecond)->Iterations(1);

// The onset front end (DESIGN §6.5) on static-clap-nlos-offplane-onset's 30 s of audio (30
// claps): detection, the short frames, and with Arg 1 each arrival's beam timing (Arg 0: the
// frame times). Counters: onsets, milliseconds per onset, and seconds of work per second of
// audio.
void BM_OnsetFrontEnd(benchmark::State& state) {
  Scenario scenario = LoadScenario("static-clap-nlos-offplane-onset");
  scenario.signal.onset.beam_timing = state.range(0) != 0;
  const ArrayRecording rec = SynthesizeRecording(scenario, TrueMesh(scenario));
  OnsetFrontEnd front_end(scenario.signal.array, rec.sample_rate_hz, scenario.signal.onset,
                          scenario.signal.srp);
  std::size_t onsets = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Onset> found = front_end.Process(rec.audio);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    onsets = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  const double audio_s = rec.audio.front().size() / rec.sample_rate_hz;
  state.counters["onsets"] = static_cast<double>(onsets);
  state.counters["ms_per_onset"] = onsets > 0 ? 1e3 * seconds / onsets : 0.0;
  state.counters["s_per_audio_s"] = seconds / audio_s;
}
BENCHMARK(BM_OnsetFrontEnd)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

// One paper-room impulse response set: 130 paths × 8 microphones plus the tails.
void BM_RoomImpulseResponsePaperRoom(benchmark::State& state) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const PathFinder finder(mesh);
  const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
  const RoomImpulseResponder responder(MicArray::Cube(0.3),
                                       ComputeRoomAcoustics(mesh, kDefaultSpeedOfSound), {}, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(responder(paths, Eigen::Quaterniond::Identity()).length());
  state.counters["paths"] = static_cast<double>(paths.size());
}
BENCHMARK(BM_RoomImpulseResponsePaperRoom)->Unit(benchmark::kMillisecond);

// The onset detector's energy in one octave (1–2 kHz; `frontend.onset.octave_bands` runs one per
// octave of the short frames' band, on every other microphone) over 30 s of 8-channel noise at
// 16 kHz: the band-pass filters of 4 microphones and the windowed sums.
void BM_BandShortTimeEnergy(benchmark::State& state) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise;
  Channels channels(8, std::vector<double>(30 * 16000));
  for (std::vector<double>& x : channels)
    for (double& v : x) v = noise(rng);
  for (auto _ : state) {
    const std::vector<double> energy = BandShortTimeEnergy(channels, 2, 16000, 1000, 2000, 32, 8);
    benchmark::DoNotOptimize(energy.data());
  }
}
BENCHMARK(BM_BandShortTimeEnergy)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace diffloc
