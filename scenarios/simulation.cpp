#include "scenarios/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <utility>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/mesh_export.h"
#include "core/ray_caster.h"
#include "core/seed.h"
#include "core/string_format.h"
#include "sim/front_end.h"
#include "sim/source_waveform.h"
#include "sim/wav_source.h"
#include "sim/wav_writer.h"

namespace diffloc {

TimedPose RobotPoseAt(const Scenario& scenario, double t) {
  TimedPose timed;
  timed.t = t;
  timed.pose.position = scenario.robot.track.At(t);
  if (!scenario.robot.track.IsStatic()) {
    const Vec3 h = scenario.robot.track.Heading(t);
    timed.pose.orientation = Eigen::AngleAxisd(std::atan2(h.y(), h.x()), Vec3::UnitZ());
  }
  return timed;
}

namespace {

// What one source emits: its class (band profile, level) and when it sounds.
struct SourceModel {
  SignalClass signal;
  std::optional<Activity> activity;
  std::optional<MonoAudio> recording;
};

// Source k's seed for `stream`: sub-stream k, so that the first source draws exactly what a lone
// source does.
std::uint64_t SourceSeed(const Scenario& scenario, SeedStream stream, std::size_t k) {
  return DeriveSeed(scenario.seed, stream, k);
}

std::string SourceKey(const Scenario& scenario, std::size_t k) {
  return scenario.sources.size() == 1 ? "source" : "sources[" + std::to_string(k) + "]";
}

SourceModel MakeSource(const Scenario& scenario, std::size_t k, bool need_waveform) {
  const SourceSpec& spec = scenario.sources[k];
  SourceModel m;
  if (spec.signal == "wav") {
    MonoAudio audio = ReadMonoAudio(spec.wav);  // read once, for both uses
    const WavAnalysis wav = AnalyzeAudio(audio, spec.wav.string());
    m.signal = {"wav", wav.profile_db, 0.0, SignalKind::kRecording};
    m.activity.emplace(wav.active, wav.duration_s, scenario.duration_s);
    if (need_waveform) m.recording = std::move(audio);
  } else {
    if (!FindSignalClass(spec.signal, &m.signal))
      throw InputError(scenario.file.string() + ": " + SourceKey(scenario, k) +
                       ".signal: unknown signal class");
    m.activity.emplace(m.signal.kind, scenario.duration_s, spec.activity,
                       SourceSeed(scenario, SeedStream::kActivity, k));
  }
  if (spec.level_db) m.signal.level_db = *spec.level_db;
  return m;
}

std::vector<SourceModel> MakeSources(const Scenario& scenario, bool need_waveform) {
  std::vector<SourceModel> models;
  for (std::size_t k = 0; k < scenario.sources.size(); ++k)
    models.push_back(MakeSource(scenario, k, need_waveform));
  return models;
}

bool IsMoving(const Scenario& scenario) {
  bool moving = !scenario.robot.track.IsStatic();
  for (const SourceSpec& source : scenario.sources) moving |= !source.track.IsStatic();
  return moving;
}

long long HopCount(const Scenario& scenario) {
  return static_cast<long long>(std::floor(scenario.duration_s / scenario.frontend_common.hop_s));
}

// One truth sample per source at hop time t.
void AppendTruth(const Scenario& scenario, const std::vector<SourceModel>& sources, double t,
                 std::vector<TruthSample>* truth) {
  for (std::size_t k = 0; k < sources.size(); ++k)
    truth->push_back({t, scenario.sources[k].track.At(t), sources[k].activity->Active(t), false,
                      static_cast<int>(k)});
}

// A front end that hears paths, hop by hop: each source's paths, recomputed as it moves.
void SimulateFromPaths(const Scenario& scenario, const std::vector<SourceModel>& sources,
                       const PathFinder& finder, const FrontEnd& front_end,
                       SimulationResult* result) {
  std::mt19937_64 rng(DeriveSeed(scenario.seed, SeedStream::kFrontEnd));
  const double hop = scenario.frontend_common.hop_s;
  const bool moving = IsMoving(scenario);
  struct Cache {
    std::vector<PropagationPath> paths;
    double time = -1e9;
    bool have = false;
  };
  std::vector<Cache> caches(sources.size());
  std::vector<SourcePaths> heard(sources.size());
  for (long long h = 0; h < HopCount(scenario); ++h) {
    const double t = h * hop;
    const Pose pose = RobotPoseAt(scenario, t).pose;
    for (std::size_t k = 0; k < sources.size(); ++k) {
      Cache& c = caches[k];
      const bool active = sources[k].activity->Active(t);
      if (active && (!c.have || (moving && t - c.time >= scenario.simulation.path_update_s))) {
        c.paths = finder.Find(scenario.sources[k].track.At(t), pose.position);
        c.time = t;
        c.have = true;
        ++result->path_computations;
        result->paths_last = c.paths.size();
      }
      heard[k] = {&c.paths, active};
    }
    OdasFrame frame;
    frame.time_stamp = h;
    frame.sources = front_end.HearPaths(heard, pose.orientation.inverse(), rng);
    result->observed.hops.push_back(std::move(frame));
    AppendTruth(scenario, sources, t, &result->truth);
  }
}

// The waveform source k emits, sampled at fs (Pa at 1 m).
std::vector<double> SourceWaveform(const Scenario& scenario, const SourceModel& source,
                                   std::size_t k, double fs) {
  const Activity& activity = *source.activity;
  if (source.recording) {
    std::vector<double> x = RecordingWaveform(*source.recording, scenario.duration_s, fs);
    if (!CalibrateLevel(activity, source.signal.level_db, fs, &x))
      throw InputError(scenario.sources[k].wav.string() + ": the recording is silent");
    return x;
  }
  const std::uint64_t seed = SourceSeed(scenario, SeedStream::kWaveform, k);
  switch (source.signal.kind) {
    case SignalKind::kClap:
      return ClapWaveform(activity, source.signal, scenario.duration_s, fs, seed);
    case SignalKind::kSpeechMale:
    case SignalKind::kSpeechFemale:
      return SpeechWaveform(activity, source.signal, scenario.duration_s, fs, seed);
    case SignalKind::kRecording:
      break;
  }
  throw InputError(scenario.file.string() + ": " + SourceKey(scenario, k) +
                   ".signal: a recording without its audio");
}

ArrayRecording Synthesize(const Scenario& scenario, const Mesh& true_mesh,
                          const std::vector<SourceModel>& sources, const PathFinder& finder) {
  const SignalFrontEndSpec& sig = scenario.signal;
  const double fs = sig.audio.sample_rate_hz;
  ArrayRecording rec;
  rec.sample_rate_hz = fs;
  rec.room = ComputeRoomAcoustics(true_mesh, scenario.SpeedOfSound());
  const bool moving = IsMoving(scenario);
  const double update = scenario.simulation.path_update_s;
  Channels clean;
  std::vector<bool> active;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const std::vector<double> x = SourceWaveform(scenario, sources[k], k, fs);
    // Each source's diffuse tails from its own sub-stream (the first's as a lone source's).
    const RoomImpulseResponder responder(
        sig.array, rec.room, sig.audio,
        k == 0 ? DeriveSeed(scenario.seed, SeedStream::kDiffuseTail)
               : MixSeed(DeriveSeed(scenario.seed, SeedStream::kDiffuseTail) ^ k));
    const Track& track = scenario.sources[k].track;
    std::shared_ptr<const ArrayImpulseResponse> ir;
    double ir_time = -1e9;
    const ImpulseResponseAt ir_at = [&](double t) {
      if (!ir || (moving && t - ir_time >= update - 1e-9)) {
        const Pose pose = RobotPoseAt(scenario, t).pose;
        const std::vector<PropagationPath> paths = finder.Find(track.At(t), pose.position);
        ir = std::make_shared<const ArrayImpulseResponse>(responder.Early(paths, pose.orientation));
        ir_time = t;
        ++rec.path_computations;
        rec.paths_last = paths.size();
      }
      return ir;
    };
    // Emission blocks as long as the path updates: a moving scene gets new responses as often as
    // the geometric front end gets new paths.
    // The tail, the same in every response, is convolved with the whole source at once.
    Channels one = RenderArraySignals(x, fs, sig.array.size(), update, ir_at, &responder.Tail());
    if (k == 0) {
      clean = std::move(one);
      active.assign(x.size(), false);
    } else {
      for (std::size_t m = 0; m < clean.size(); ++m)
        for (std::size_t i = 0; i < clean[m].size() && i < one[m].size(); ++i)
          clean[m][i] += one[m][i];
    }
    for (std::size_t i = 0; i < active.size(); ++i)
      active[i] = active[i] || sources[k].activity->Active(i / fs);
  }
  const std::size_t samples = active.size();
  Channels noise(clean.size(), std::vector<double>(samples, 0.0));
  AddSensorNoise(scenario.frontend_common.noise_level_db, fs,
                 DeriveSeed(scenario.seed, SeedStream::kSensorNoise), &noise);
  if (sig.snr_db) {
    // Scale the noise to the requested SNR over the active samples.
    const double scale = std::pow(10.0, (MeasuredSnrDb(clean, noise, active) - *sig.snr_db) / 20.0);
    for (auto& channel : noise)
      for (double& v : channel) v *= scale;
  }
  rec.snr_db = MeasuredSnrDb(clean, noise, active);
  rec.audio = std::move(clean);
  // Held as audio.wav holds it, in 32-bit float samples: the front ends hear the recording as
  // written, so `diffloc doa` on audio.wav reproduces observations.json exactly.
  for (std::size_t m = 0; m < rec.audio.size(); ++m)
    for (std::size_t i = 0; i < samples; ++i)
      rec.audio[m][i] = static_cast<float>(rec.audio[m][i] + noise[m][i]);
  return rec;
}

// A front end that hears audio: the recording rendered, then heard.
void SimulateFromAudio(const Scenario& scenario, const Mesh& true_mesh,
                       const std::vector<SourceModel>& sources, const PathFinder& finder,
                       const FrontEnd& front_end, SimulationResult* result) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  result->recording = Synthesize(scenario, true_mesh, sources, finder);
  result->path_computations = result->recording.path_computations;
  result->paths_last = result->recording.paths_last;
  const auto synthesized = Clock::now();
  result->synthesis_s = std::chrono::duration<double>(synthesized - start).count();

  result->observed = front_end.HearAudio(result->recording.audio, HopCount(scenario));
  for (long long h = 0; h < HopCount(scenario); ++h)
    AppendTruth(scenario, sources, h * scenario.frontend_common.hop_s, &result->truth);
  result->hearing_s = std::chrono::duration<double>(Clock::now() - synthesized).count();
}

}  // namespace

ArrayRecording SynthesizeRecording(const Scenario& scenario, const Mesh& true_mesh) {
  ValidateScenarioGeometry(scenario, true_mesh);
  const std::vector<SourceModel> sources = MakeSources(scenario, true);
  const PathFinder finder(true_mesh, scenario.MakePathOptions());
  return Synthesize(scenario, true_mesh, sources, finder);
}

SimulationResult Simulate(const Scenario& scenario, const Mesh& true_mesh) {
  ValidateScenarioGeometry(scenario, true_mesh);
  const bool hears_audio = scenario.HearsAudio();
  const std::vector<SourceModel> sources = MakeSources(scenario, hears_audio);
  std::vector<SignalClass> signals;
  for (const SourceModel& m : sources) signals.push_back(m.signal);
  const std::unique_ptr<FrontEnd> front_end =
      MakeFrontEnd(scenario.frontend, scenario.MakeFrontEndContext(signals));
  const PathFinder finder(true_mesh, scenario.MakePathOptions());
  SimulationResult result;
  if (hears_audio) {
    SimulateFromAudio(scenario, true_mesh, sources, finder, *front_end, &result);
  } else {
    SimulateFromPaths(scenario, sources, finder, *front_end, &result);
  }
  // Line of sight, per source sampled every 0.1 s and held (it changes slowly).
  const RayCaster caster(true_mesh);
  std::vector<bool> los(sources.size(), false);
  std::vector<double> los_time(sources.size(), -1e9);
  for (TruthSample& s : result.truth) {
    const std::size_t k = static_cast<std::size_t>(s.source_id);
    if (s.t - los_time[k] >= 0.1 - 1e-12) {
      los[k] = !caster.Occluded(s.source, RobotPoseAt(scenario, s.t).pose.position);
      los_time[k] = s.t;
    }
    s.los = los[k];
  }
  for (double t = 0; t <= scenario.duration_s + 1e-9; t += 0.1)
    result.poses.push_back(RobotPoseAt(scenario, t));
  return result;
}

int TruthSourceCount(const std::vector<TruthSample>& truth) {
  int count = 0;
  for (const TruthSample& s : truth) count = std::max(count, s.source_id + 1);
  return count;
}

std::vector<TruthSample> TruthOfSource(const std::vector<TruthSample>& truth, int k) {
  std::vector<TruthSample> out;
  for (const TruthSample& s : truth)
    if (s.source_id == k) out.push_back(s);
  return out;
}

std::string TruthToCsv(const std::vector<TruthSample>& truth) {
  std::string csv = "t,x,y,z,active,los,source\n";
  for (const TruthSample& s : truth)
    csv += StringPrintf("%.6f,%.6f,%.6f,%.6f,%d,%d,%d\n", s.t, s.source.x(), s.source.y(),
                        s.source.z(), s.active ? 1 : 0, s.los ? 1 : 0, s.source_id);
  return csv;
}

std::vector<TruthSample> ReadTruthCsv(const std::filesystem::path& path) {
  const CsvTable table = ReadCsvFile(path, {"t,x,y,z,active,los,source", "t,x,y,z,active,los"});
  std::vector<TruthSample> out;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<std::string>& f = table.rows[i];
    const std::string where = table.Where(i);
    TruthSample s;
    s.t = CsvNumber(f[0], where, "t");
    s.source =
        Vec3(CsvNumber(f[1], where, "x"), CsvNumber(f[2], where, "y"), CsvNumber(f[3], where, "z"));
    s.active = CsvNumber(f[4], where, "active") != 0;
    s.los = CsvNumber(f[5], where, "los") != 0;
    if (f.size() > 6) s.source_id = CsvSourceId(f[6], where, kMaxSources);
    if (!out.empty())
      CheckTimeThenSource(s.t, s.source_id, out.back().t, out.back().source_id, where);
    out.push_back(s);
  }
  return out;
}

void WriteSimulation(const SimulationResult& result, const Scenario& scenario,
                     const Mesh& localizer_mesh, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create folder: " + ec.message());
  WriteFileAtomically(
      dir / "observations.json",
      WriteOdasSsl(result.observed.Frames(), scenario.frontend_common.max_directions));
  std::string poses =
      "# diffloc robot (array) poses, TUM RGB-D format: timestamp tx ty tz qx qy qz qw\n";
  std::string line;
  for (const auto& [t, p] : result.poses) {
    const Eigen::Quaterniond& q = p.orientation;
    line = StringPrintf("%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", t, p.position.x(),
                        p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w());
    poses += line;
  }
  WriteFileAtomically(dir / "poses.txt", poses);
  WriteFileAtomically(dir / "truth.csv", TruthToCsv(result.truth));
  ExportMesh(localizer_mesh, dir / "localizer_mesh.ply");
  WriteFileAtomically(dir / "scenario.yaml", ScenarioToYaml(scenario));
  const ArrayRecording& rec = result.recording;
  if (!rec.audio.empty())
    WriteMultichannelWav(dir / "audio.wav", rec.audio,
                         static_cast<int>(std::lround(rec.sample_rate_hz)));
}

}  // namespace diffloc
