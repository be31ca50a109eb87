// diffloc: running a scenario through the forward simulator — what the robot would record.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "core/trajectory.h"
#include "scenarios/scenario.h"
#include "sim/array_signal.h"
#include "sim/odas_writer.h"
#include "sim/onset_front_end.h"
#include "sim/room_acoustics.h"

namespace diffloc {

struct TruthSample {
  double t = 0;
  Vec3 source = Vec3::Zero();  // the source's position
  bool active = false;
  bool los = false;   // the direct path from source to array is unoccluded
  int source_id = 0;  // which of the scenario's sources (0 for a lone one)
};

// 1 + the largest source_id in `truth` (0 when it is empty).
int TruthSourceCount(const std::vector<TruthSample>& truth);
// Source k's samples of `truth`, in time order.
std::vector<TruthSample> TruthOfSource(const std::vector<TruthSample>& truth, int k);

// What the array records in a scenario (the first half of a front end that hears audio).
struct ArrayRecording {
  Channels audio;  // per microphone, pascals, the scenario's duration
  double sample_rate_hz = 0;
  double snr_db = 0;  // over the samples where the source is active
  RoomAcoustics room;
  std::size_t path_computations = 0;
  std::size_t paths_last = 0;
};

struct SimulationResult {
  // What the front end reported: its hops (directions in the array's frame) and, for kind
  // onset, the onsets; observed.Frames() is what the localizer reads.
  Observations observed;
  std::vector<TimedPose> poses;    // the array's, every 0.1 s
  std::vector<TruthSample> truth;  // one per source per hop, by time, then source
  std::size_t path_computations = 0;
  std::size_t paths_last = 0;  // paths found at the last computation
  // A front end that hears audio: the recording it heard (audio empty otherwise), and the time
  // spent on synthesis (paths, impulse responses, convolution, noise) and on hearing it.
  ArrayRecording recording;
  double synthesis_s = 0, hearing_s = 0;
};

// The robot's pose at t: position from its track, yaw along its direction of travel.
TimedPose RobotPoseAt(const Scenario& scenario, double t);

// Simulates the whole scenario on its true mesh with its front end: one that hears paths gets
// each hop's paths; for one that hears audio, the array's recording is rendered
// (SynthesizeRecording) and heard. Deterministic for the scenario's seed.
SimulationResult Simulate(const Scenario& scenario, const Mesh& true_mesh);

// Renders the scenario's audio at its array (signal-level front end settings, whatever the
// scenario's front end): the source waveform through per-microphone room impulse responses,
// recomputed every path_update_s while anything moves, plus sensor noise, rounded to 32-bit floats
// as audio.wav stores it. Deterministic for the scenario's seed. Throws InputError.
ArrayRecording SynthesizeRecording(const Scenario& scenario, const Mesh& true_mesh);

// truth.csv (DESIGN §8): t,x,y,z,active,los,source — one row per source per hop, by time, then
// source; read back by ReadTruthCsv below.
std::string TruthToCsv(const std::vector<TruthSample>& truth);
// Reads truth.csv, also without its source column (an older file: every row source 0). Throws
// InputError "FILE:LINE: …" for another header, a malformed row, a source id outside 0 …
// kMaxSources − 1, or rows out of order (time, then source, each pair once).
std::vector<TruthSample> ReadTruthCsv(const std::filesystem::path& path);

// Writes observations.json (ODAS SSL), poses.txt (TUM), truth.csv, localizer_mesh.ply, the
// resolved scenario.yaml and, for a front end that hears audio, audio.wav (one float channel per
// microphone, pascals) into `dir` (created if needed); each file atomically.
void WriteSimulation(const SimulationResult& result, const Scenario& scenario,
                     const Mesh& localizer_mesh, const std::filesystem::path& dir);

}  // namespace diffloc
