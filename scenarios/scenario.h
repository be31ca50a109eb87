// diffloc: a scenario — the room, the source, the robot and the simulator's settings
// (DESIGN §7). Parsed from YAML and written back in exactly one place
// (scenario_yaml.cpp, the plain keys from the tables of scenario_keys.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/mesh_loader.h"
#include "core/propagation_paths.h"
#include "scenarios/room_builder.h"
#include "sim/front_end.h"
#include "sim/front_end_common.h"
#include "sim/geometric_front_end.h"
#include "sim/impulse_response.h"
#include "sim/mic_array.h"
#include "sim/onset_front_end.h"
#include "sim/source_signal.h"
#include "sim/srp_phat.h"
#include "sim/track.h"

namespace diffloc {

struct SourceSpec {
  std::string signal = "clap";     // a signal class (sim/source_signal.h), or "wav"
  std::filesystem::path wav;       // with signal: wav, the recording (looped over the duration)
  std::optional<double> level_db;  // overrides the class's level at 1 m (required for wav)
  ActivityOptions activity;
  Track track;
};

struct RobotSpec {
  // The array's centre; its orientation follows the direction of travel (yaw only), identity
  // for a static robot.
  Track track;
};

// What the localizer gets as its map: the true mesh or a reconstruction of it (DESIGN §5.4).
struct LocalizerMeshSpec {
  bool reconstructed = true;
  ReconstructionOptions reconstruction;
};

struct SimulationSpec {
  int max_order = 3;
  int max_diffractions = 2;
  double temperature_c = 20.0;  // sets the speed of sound
  double path_update_s = 0.05;  // paths are recomputed this often while anything moves
};

// The signal-level front end (DESIGN §6.4): the array, the audio synthesis and SRP-PHAT. Its hop,
// number of directions and background noise level are Scenario::frontend_common's.
struct SignalFrontEndSpec {
  MicArray array = MicArray::Cube(0.3);
  ImpulseResponseOptions audio;  // speed_of_sound is set from the scenario's temperature
  SrpPhatOptions srp;            // hop and max_directions are set from the shared keys
  OnsetOptions onset;            // frontend.onset: the onset kind's own settings (DESIGN §6.5)
  // Sensor noise at this SNR (dB, over the active samples of all microphones) instead of at
  // noise_level_db.
  std::optional<double> snr_db;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;  // where it came from ("builtin:NAME" for built-in ones)
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  // The room: a built-in or described box room, or a mesh file.
  std::optional<BoxRoom> room;
  std::filesystem::path mesh_file;
  MeshLoadOptions mesh_options;
  // For a mesh file: the material of every surface whose name is not in the material table
  // (scans and most exports name none).
  std::string mesh_default_material = "plaster";
  LocalizerMeshSpec localizer_mesh;
  // The sources, never empty: `source:` in the YAML gives one, `sources:` a list (several sound
  // at once; the simulator hears their sum). Each has its own signal, activity and track; the
  // first draws its randomness from the scenario's seed streams as a lone source does, source k
  // from sub-stream k of the same streams (its diffuse tail from the tail stream's seed mixed
  // with k; scenarios/simulation.cpp).
  std::vector<SourceSpec> sources{SourceSpec{}};
  RobotSpec robot;
  SimulationSpec simulation;
  // Which front end turns the sound field into directions (DESIGN §6): a name in
  // FrontEndTypes() (sim/front_end.h), as frontend.kind gives it.
  std::string frontend = "geometric";
  FrontEndCommon frontend_common;  // hop, directions per hop, noise level: both kinds
  GeometricFrontEndOptions geometric;
  SignalFrontEndSpec signal;

  double SpeedOfSound() const;
  // Whether the front end hears the array's audio (which `simulate` then renders).
  bool HearsAudio() const;
  // What the front end is built from, for sources of band profiles `sources` (in the order of
  // `sources`; none for a front end that hears audio).
  FrontEndContext MakeFrontEndContext(const std::vector<SignalClass>& sources) const;
  PathOptions MakePathOptions() const;
};

// Parses YAML text; `origin` names it in error messages and relative mesh paths resolve against
// `base_dir`. Every key has a default; an unknown key, a wrong type or a bad value throws
// InputError "ORIGIN:LINE: KEY: what is wrong".
Scenario ParseScenario(const std::string& text, const std::string& origin,
                       const std::filesystem::path& base_dir);

// The front-end settings `diffloc doa --settings` reads: YAML holding one `frontend:` section in
// a scenario's form (kind, hop_s, max_directions, array, srp, onset, …), read into *s's front-end
// fields as ParseScenario reads them, the kind defaulting to s->frontend. *s's other fields stay
// as they are (its temperature sets the speed of sound); an empty text changes nothing but the
// derived fields; any other top-level key is refused. Throws InputError "ORIGIN:LINE: KEY: …".
void ParseFrontEndSettings(const std::string& text, const std::string& origin, Scenario* s);
// A built-in scenario's name (scenarios/scenario_grid.h) or a YAML file's path. Throws
// InputError.
Scenario LoadScenario(const std::string& name_or_path);

// The simulator's (true) mesh and the localizer's mesh. Throw InputError.
Mesh TrueMesh(const Scenario& scenario);
Mesh LocalizerMesh(const Scenario& scenario);

// The most sources a scenario may hold (ODAS tracks four directions at once).
inline constexpr int kMaxSources = 4;

// Checks what needs the geometry: every source's and the robot's tracks stay in the air (inside
// the room, outside every obstacle, and the source at least 0.1 m from any surface) for the
// whole duration. Throws InputError naming the scenario and the key.
void ValidateScenarioGeometry(const Scenario& scenario, const Mesh& true_mesh);

// The scenario written back as YAML with every default filled in (the "resolved" copy).
std::string ScenarioToYaml(const Scenario& scenario);

// Every plain key of the scenario YAML (numbers and flags, from the tables that read and write
// them) as "section.key", with its default as YAML writes it and one line of what it means.
// Tracks, rooms, files and choices are not in it (a resolved scenario.yaml shows them).
struct ScenarioKeyDoc {
  std::string key, value, meaning;
};
std::vector<ScenarioKeyDoc> ScenarioKeyDocs();

}  // namespace diffloc
