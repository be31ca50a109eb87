#include "scenarios/simulation.h"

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

// What the source emits: its class (band profile, level) and when it sounds.
struct SourceModel {
  SignalClass signal;
  std::optional<Activity> activity;
  std::optional<MonoAudio> recording;
};

SourceModel MakeSource(const Scenario& scenario, bool need_waveform) {
  SourceModel m;
  if (scenario.source.signal == "wav") {
    MonoAudio audio = ReadMonoAudio(scenario.source.wav);  // read once, for both uses
    const WavAnalysis wav = AnalyzeAudio(audio, scenario.source.wav.string());
    m.signal = {"wav", wav.profile_db, 0.0, SignalKind::kRecording};
    m.activity.emplace(wav.active, wav.duration_s, scenario.duration_s);
    if (need_waveform) m.recording = std::move(audio);
  } else {
    if (!FindSignalClass(scenario.source.signal, &m.signal))
      throw InputError(scenario.file.string() + ": source.signal: unknown signal class");
    m.activity.emplace(m.signal.kind, scenario.duration_s, scenario.source.activity,
                       DeriveSeed(scenario.seed, SeedStream::kActivity));
  }
  if (scenario.source.level_db) m.signal.level_db = *scenario.source.level_db;
  return m;
}

bool IsMoving(const Scenario& scenario) {
  return !scenario.source.track.IsStatic() || !scenario.robot.track.IsStatic();
}

long long HopCount(const Scenario& scenario) {
  return static_cast<long long>(std::floor(scenario.duration_s / scenario.frontend_common.hop_s));
}

// A front end that hears paths, hop by hop.
void SimulateFromPaths(const Scenario& scenario, const SourceModel& source,
                       const PathFinder& finder, const FrontEnd& front_end,
                       SimulationResult* result) {
  std::mt19937_64 rng(DeriveSeed(scenario.seed, SeedStream::kFrontEnd));
  const double hop = scenario.frontend_common.hop_s;
  const bool moving = IsMoving(scenario);
  std::vector<PropagationPath> paths;
  double paths_time = -1e9;
  bool have_paths = false;
  for (long long h = 0; h < HopCount(scenario); ++h) {
    const double t = h * hop;
    const bool active = source.activity->Active(t);
    const Vec3 position = scenario.source.track.At(t);
    const Pose pose = RobotPoseAt(scenario, t).pose;
    if (active &&
        (!have_paths || (moving && t - paths_time >= scenario.simulation.path_update_s))) {
      paths = finder.Find(position, pose.position);
      paths_time = t;
      have_paths = true;
      ++result->path_computations;
      result->paths_last = paths.size();
    }
    OdasFrame frame;
    frame.time_stamp = h;
    frame.sources = front_end.HearPaths(paths, active, pose.orientation.inverse(), rng);
    result->observed.hops.push_back(std::move(frame));
    result->truth.push_back({t, position, active, false});
  }
}

// The waveform the source emits, sampled at fs (Pa at 1 m).
std::vector<double> SourceWaveform(const Scenario& scenario, const SourceModel& source, double fs) {
  const Activity& activity = *source.activity;
  if (source.recording) {
    std::vector<double> x = RecordingWaveform(*source.recording, scenario.duration_s, fs);
    if (!CalibrateLevel(activity, source.signal.level_db, fs, &x))
      throw InputError(scenario.source.wav.string() + ": the recording is silent");
    return x;
  }
  const std::uint64_t seed = DeriveSeed(scenario.seed, SeedStream::kWaveform);
  switch (source.signal.kind) {
    case SignalKind::kClap:
      return ClapWaveform(activity, source.signal, scenario.duration_s, fs, seed);
    case SignalKind::kSpeechMale:
    case SignalKind::kSpeechFemale:
      return SpeechWaveform(activity, source.signal, scenario.duration_s, fs, seed);
    case SignalKind::kRecording:
      break;
  }
  throw InputError(scenario.file.string() + ": source.signal: a recording without its audio");
}

ArrayRecording Synthesize(const Scenario& scenario, const Mesh& true_mesh,
                          const SourceModel& source, const PathFinder& finder) {
  const SignalFrontEndSpec& sig = scenario.signal;
  const double fs = sig.audio.sample_rate_hz;
  const Activity& activity = *source.activity;
  const std::vector<double> x = SourceWaveform(scenario, source, fs);
  ArrayRecording rec;
  rec.sample_rate_hz = fs;
  rec.room = ComputeRoomAcoustics(true_mesh, scenario.SpeedOfSound());
  const RoomImpulseResponder responder(sig.array, rec.room, sig.audio,
                                       DeriveSeed(scenario.seed, SeedStream::kDiffuseTail));
  const bool moving = IsMoving(scenario);
  std::shared_ptr<const ArrayImpulseResponse> ir;
  double ir_time = -1e9;
  const double update = scenario.simulation.path_update_s;
  const ImpulseResponseAt ir_at = [&](double t) {
    if (!ir || (moving && t - ir_time >= update - 1e-9)) {
      const Pose pose = RobotPoseAt(scenario, t).pose;
      const std::vector<PropagationPath> paths =
          finder.Find(scenario.source.track.At(t), pose.position);
      ir = std::make_shared<const ArrayImpulseResponse>(responder(paths, pose.orientation));
      ir_time = t;
      ++rec.path_computations;
      rec.paths_last = paths.size();
    }
    return ir;
  };
  // Emission blocks as long as the path updates: a moving scene gets new responses as often as
  // the geometric front end gets new paths.
  Channels clean = RenderArraySignals(x, fs, sig.array.size(), update, ir_at);
  Channels noise(clean.size(), std::vector<double>(x.size(), 0.0));
  std::vector<bool> active(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) active[i] = activity.Active(i / fs);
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
    for (std::size_t i = 0; i < x.size(); ++i)
      rec.audio[m][i] = static_cast<float>(rec.audio[m][i] + noise[m][i]);
  return rec;
}

// A front end that hears audio: the recording rendered, then heard.
void SimulateFromAudio(const Scenario& scenario, const Mesh& true_mesh, const SourceModel& source,
                       const PathFinder& finder, const FrontEnd& front_end,
                       SimulationResult* result) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  result->recording = Synthesize(scenario, true_mesh, source, finder);
  result->path_computations = result->recording.path_computations;
  result->paths_last = result->recording.paths_last;
  const auto synthesized = Clock::now();
  result->synthesis_s = std::chrono::duration<double>(synthesized - start).count();

  result->observed = front_end.HearAudio(result->recording.audio, HopCount(scenario));
  for (long long h = 0; h < HopCount(scenario); ++h) {
    const double t = h * scenario.frontend_common.hop_s;
    result->truth.push_back({t, scenario.source.track.At(t), source.activity->Active(t), false});
  }
  result->hearing_s = std::chrono::duration<double>(Clock::now() - synthesized).count();
}

}  // namespace

ArrayRecording SynthesizeRecording(const Scenario& scenario, const Mesh& true_mesh) {
  ValidateScenarioGeometry(scenario, true_mesh);
  const SourceModel source = MakeSource(scenario, true);
  const PathFinder finder(true_mesh, scenario.MakePathOptions());
  return Synthesize(scenario, true_mesh, source, finder);
}

SimulationResult Simulate(const Scenario& scenario, const Mesh& true_mesh) {
  ValidateScenarioGeometry(scenario, true_mesh);
  const bool hears_audio = scenario.HearsAudio();
  const SourceModel source = MakeSource(scenario, hears_audio);
  const std::unique_ptr<FrontEnd> front_end =
      MakeFrontEnd(scenario.frontend, scenario.MakeFrontEndContext(source.signal));
  const PathFinder finder(true_mesh, scenario.MakePathOptions());
  SimulationResult result;
  if (hears_audio) {
    SimulateFromAudio(scenario, true_mesh, source, finder, *front_end, &result);
  } else {
    SimulateFromPaths(scenario, source, finder, *front_end, &result);
  }
  // Line of sight, sampled every 0.1 s and held (it changes slowly).
  const RayCaster caster(true_mesh);
  bool los = false;
  double los_time = -1e9;
  for (TruthSample& s : result.truth) {
    if (s.t - los_time >= 0.1 - 1e-12) {
      los = !caster.Occluded(s.source, RobotPoseAt(scenario, s.t).pose.position);
      los_time = s.t;
    }
    s.los = los;
  }
  for (double t = 0; t <= scenario.duration_s + 1e-9; t += 0.1)
    result.poses.push_back(RobotPoseAt(scenario, t));
  return result;
}

std::string TruthToCsv(const std::vector<TruthSample>& truth) {
  std::string csv = "t,x,y,z,active,los\n";
  std::string line;
  for (const TruthSample& s : truth) {
    line = StringPrintf("%.6f,%.6f,%.6f,%.6f,%d,%d\n", s.t, s.source.x(), s.source.y(),
                        s.source.z(), s.active ? 1 : 0, s.los ? 1 : 0);
    csv += line;
  }
  return csv;
}

std::vector<TruthSample> ReadTruthCsv(const std::filesystem::path& path) {
  const CsvTable table = ReadCsvFile(path, {"t,x,y,z,active,los"});
  std::vector<TruthSample> out;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<std::string>& f = table.rows[i];
    const std::string where = path.string() + ":" + std::to_string(table.lines[i]) + ": ";
    TruthSample s;
    s.t = CsvNumber(f[0], where, "t");
    s.source =
        Vec3(CsvNumber(f[1], where, "x"), CsvNumber(f[2], where, "y"), CsvNumber(f[3], where, "z"));
    s.active = CsvNumber(f[4], where, "active") != 0;
    s.los = CsvNumber(f[5], where, "los") != 0;
    if (!out.empty() && !(s.t > out.back().t)) throw InputError(where + "t must increase");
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
