// Scenario YAML into structs (DESIGN §7); scenario_yaml_write.cpp is the way back. The plain keys
// of each struct come from one table (scenario_keys.cpp) for both directions.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_grid.h"
#include "scenarios/scenario_keys.h"
#include "scenarios/yaml_reader.h"

namespace diffloc {

namespace {

Track ReadTrack(YamlMap& m, const std::string& what) {
  Track track;
  const bool has_position = m.Has("position"), has_waypoints = m.Has("waypoints");
  m.Require(has_position != has_waypoints, "",
            what + " needs exactly one of 'position' and 'waypoints'");
  if (has_position) {
    track.waypoints = {m.Vector3("position", Vec3::Zero())};
    m.Require(!m.Has("speed_mps"), "speed_mps", "a static position has no speed");
  } else {
    track.waypoints = m.Vector3List("waypoints");
    m.Require(track.waypoints.size() >= 2, "waypoints", "give at least two waypoints");
    track.speed_mps = m.Number("speed_mps", 0.0);
    m.Require(track.speed_mps > 0, "speed_mps", "must be positive");
  }
  return track;
}

ActivityOptions ReadActivity(YamlMap m) {
  ActivityOptions a;
  ReadKeys(m, ActivityKeys(), &a);
  std::string why;
  m.Require(a.IsValid(&why), "", why);
  m.Finish();
  return a;
}

// One source's mapping (`source:` or an entry of `sources:`, named `what` in messages).
SourceSpec ReadSource(YamlMap& src, const std::string& what,
                      const std::filesystem::path& base_dir) {
  SourceSpec source;
  std::vector<std::string> signals = SignalClassNames();
  signals.push_back("wav");
  source.signal = src.String("signal", source.signal, signals);
  if (src.Has("level_db")) source.level_db = src.Number("level_db", 0);
  if (source.signal == "wav") {
    const std::string file = src.String("wav", "");
    src.Require(!file.empty(), "wav", "signal: wav needs the recording's file");
    source.wav =
        std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
    src.Require(std::filesystem::exists(source.wav), "wav", "no such file: " + source.wav.string());
    src.Require(source.level_db.has_value(), "level_db",
                "a recording needs its level at 1 m (dB SPL): the file's digital level is not one");
  } else {
    src.Require(!src.Has("wav"), "wav", "only with signal: wav");
  }
  source.track = ReadTrack(src, what);
  source.activity = ReadActivity(src.Map("activity"));
  src.Finish();
  return source;
}

std::vector<std::string> MaterialNames() {
  std::vector<std::string> names;
  for (const Material& m : MaterialTable()) names.push_back(m.name);
  return names;
}

BoxRoom ReadRoom(YamlMap m) {
  BoxRoom room;
  if (m.Has("builtin")) {
    const std::string name = m.String("builtin", "", BuiltinRoomNames());
    room = *BuiltinRoom(name);
    m.Finish();  // a built-in room is taken as it is
    return room;
  }
  room.size = m.Vector3("size", room.size);
  for (const auto& r : m.NumberRows("footprint", 4))
    room.footprint.push_back({r[0], r[1], r[2], r[3]});
  const auto materials = MaterialNames();
  room.floor_material = m.String("floor_material", room.floor_material, materials);
  room.wall_material = m.String("wall_material", room.wall_material, materials);
  room.ceiling_material = m.String("ceiling_material", room.ceiling_material, materials);
  for (YamlMap& o : m.MapList("obstacles")) {
    BoxObstacle obstacle;
    obstacle.center_xy = o.Vector2("center", obstacle.center_xy);
    obstacle.size = o.Vector3("size", obstacle.size);
    obstacle.material = o.String("material", obstacle.material, materials);
    o.Finish();
    room.obstacles.push_back(obstacle);
  }
  std::string why;
  m.Require(room.IsValid(&why), "", why);
  m.Finish();
  return room;
}

// The `frontend:` section (DESIGN §7): a kind's name alone or a mapping with its settings; the
// kind defaults to s->frontend. Keys of another kind than the one named are refused.
void ReadFrontEnd(YamlMap& top, Scenario* scenario) {
  Scenario& s = *scenario;
  // The front end's kind: a name in FrontEndTypes() (the choices are checked by the reader).
  std::vector<std::string> kinds;
  for (const FrontEndType& t : FrontEndTypes()) kinds.push_back(t.name);
  auto read_kind = [&](YamlMap& map, const std::string& key) {
    return map.String(key, s.frontend, kinds);
  };
  if (top.IsScalar("frontend")) {
    s.frontend = read_kind(top, "frontend");
  } else {
    YamlMap fe = top.Map("frontend");
    s.frontend = read_kind(fe, "kind");
    const bool geometric = !s.HearsAudio();
    const bool onset = s.frontend == "onset";
    GeometricFrontEndOptions& g = s.geometric;
    ReadKeys(fe, SharedFrontEndKeys(), &s.frontend_common);
    // Keys of one kind only: given for the other, they would be silently ignored.
    for (const auto& field : GeometricFrontEndKeys())
      fe.Require(
          geometric || !fe.Has(field.key), field.key,
          "only for the kinds that hear paths (" + FrontEndNames(FrontEndInput::kPaths) + ")");
    for (const char* key : {"array", "audio", "srp"})
      fe.Require(
          !geometric || !fe.Has(key), key,
          "only for the kinds that hear audio (" + FrontEndNames(FrontEndInput::kAudio) + ")");
    fe.Require(onset || !fe.Has("onset"), "onset", "only for kind: onset");
    ReadKeys(fe, GeometricFrontEndKeys(), &g);
    std::string why;
    fe.Require(s.frontend_common.IsValid(&why), "", why);
    fe.Require(g.IsValid(&why), "", why);

    SignalFrontEndSpec& sig = s.signal;
    {
      YamlMap array = fe.Map("array");
      array.Require(!(array.Has("side_m") && array.Has("microphones")), "",
                    "give side_m (a cube) or microphones, not both");
      if (array.Has("microphones")) {
        sig.array.positions = array.Vector3List("microphones");
      } else {
        const double side = array.Number("side_m", 0.3);
        array.Require(side >= 0.02 && side <= 5, "side_m", "must be in [0.02, 5] m");
        sig.array = MicArray::Cube(side);
      }
      array.Require(sig.array.IsValid(&why), "microphones", why);
      array.Finish();
    }
    {
      YamlMap audio = fe.Map("audio");
      ImpulseResponseOptions& a = sig.audio;
      ReadKeys(audio, AudioKeys(), &a);
      if (audio.Has("snr_db")) {
        sig.snr_db = audio.Number("snr_db", 0);
        audio.Require(*sig.snr_db > -30 && *sig.snr_db < 120, "snr_db", "must be in (-30, 120) dB");
      }
      audio.Require(a.IsValid(&why), "", why);
      audio.Finish();
    }
    {
      YamlMap srp = fe.Map("srp");
      SrpPhatOptions& o = sig.srp;
      ReadKeys(srp, SrpKeys(), &o);
      srp.Require(o.max_frequency_hz <= 0.5 * sig.audio.sample_rate_hz, "max_frequency_hz",
                  "must not exceed half the sample rate");
      srp.Require(!srp.Has("onset"), "onset",
                  "the onset front end is a kind of its own: frontend.kind: onset, its settings "
                  "under frontend.onset");
      srp.Finish();
    }
    {
      YamlMap m = fe.Map("onset");
      OnsetOptions& on = sig.onset;
      ReadKeys(m, OnsetKeys(), &on);
      m.Require(on.IsValid(&why), "", why);
      m.Require(on.max_frequency_hz <= 0.5 * sig.audio.sample_rate_hz, "max_frequency_hz",
                "must not exceed half the sample rate");
      m.Finish();
    }
    const double hop = s.frontend_common.hop_s * sig.audio.sample_rate_hz;
    fe.Require(geometric || std::abs(hop - std::round(hop)) < 1e-6, "hop_s",
               "must be a whole number of samples at the sample rate");
    fe.Finish();
  }
}

// What the audio front ends derive from the shared keys and the temperature: the hop in samples,
// the directions per hop and the speed of sound.
void FinishSignalFrontEnd(Scenario* scenario) {
  Scenario& s = *scenario;
  // The signal front end's hop is the shared hop in samples.
  SignalFrontEndSpec& sig = s.signal;
  sig.srp.hop = std::max(
      1, static_cast<int>(std::lround(s.frontend_common.hop_s * sig.audio.sample_rate_hz)));
  sig.srp.max_directions = s.frontend_common.max_directions;
  sig.audio.speed_of_sound = sig.srp.speed_of_sound = s.SpeedOfSound();
  std::string why;
  if (s.HearsAudio() && !sig.srp.IsValid(&why))
    throw InputError(s.file.string() + ": frontend.srp: " + why);
}

YAML::Node LoadYamlText(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

// The stages of ParseScenario, in the order a scenario file reads: each reads its own keys of
// `top` into *s and finishes its own map (so an unknown key names its section).

// mesh: a room from a file instead of `room:`.
void ReadMeshFile(YamlMap& top, const std::filesystem::path& base_dir, Scenario* s) {
  YamlMap mesh = top.Map("mesh");
  const std::string file = mesh.String("file", "");
  mesh.Require(!file.empty(), "file", "a mesh file is required");
  s->mesh_file =
      std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
  s->mesh_options.scale = mesh.Number("scale", 1.0);
  mesh.Require(s->mesh_options.scale > 0, "scale", "must be positive");
  s->mesh_options.up_axis = mesh.String("up", "z", {"z", "y"}) == "y" ? UpAxis::kY : UpAxis::kZ;
  s->mesh_default_material = mesh.String("material", s->mesh_default_material, MaterialNames());
  mesh.Require(std::filesystem::exists(s->mesh_file), "file",
               "no such file: " + s->mesh_file.string());
  mesh.Finish();
}

// localizer_mesh: the robot's mesh (reconstructed from the room by default).
void ReadLocalizerMesh(YamlMap& top, Scenario* s) {
  YamlMap lm = top.Map("localizer_mesh");
  s->localizer_mesh.reconstructed = lm.Boolean("reconstructed", s->room.has_value());
  lm.Require(!(s->localizer_mesh.reconstructed && !s->room), "reconstructed",
             "a reconstruction is made from a room description, not from a mesh file");
  ReconstructionOptions& r = s->localizer_mesh.reconstruction;
  ReadKeys(lm, ReconstructionKeys(), &r);
  r.seed = lm.Unsigned("seed", s->seed);
  std::string why;
  lm.Require(r.IsValid(&why), "", why);
  lm.Finish();
}

// source: (one) or sources: (a list of 1 to kMaxSources).
void ReadSources(YamlMap& top, const std::filesystem::path& base_dir, Scenario* s) {
  top.Require(top.Has("source") || top.Has("sources"), "source",
              "a scenario needs a source (source: one, or sources: a list)");
  top.Require(!(top.Has("source") && top.Has("sources")), "sources",
              "give either source: (one) or sources: (a list), not both");
  if (top.Has("source")) {
    YamlMap src = top.Map("source");
    s->sources = {ReadSource(src, "source", base_dir)};
    return;
  }
  std::vector<YamlMap> list = top.MapList("sources");
  top.Require(!list.empty() && list.size() <= static_cast<std::size_t>(kMaxSources), "sources",
              "give 1 to " + std::to_string(kMaxSources) + " sources (found " +
                  std::to_string(list.size()) + ")");
  s->sources.clear();
  for (std::size_t k = 0; k < list.size(); ++k)
    s->sources.push_back(ReadSource(list[k], "sources[" + std::to_string(k) + "]", base_dir));
}

void ReadRobot(YamlMap& top, Scenario* s) {
  YamlMap robot = top.Map("robot");
  top.Require(top.Has("robot"), "robot", "a scenario needs a robot");
  s->robot.track = ReadTrack(robot, "robot");
  robot.Finish();
}

// simulation: the simulator's settings.
void ReadSimulation(YamlMap& top, Scenario* s) {
  YamlMap sim = top.Map("simulation");
  SimulationSpec& spec = s->simulation;
  ReadKeys(sim, SimulationKeys(), &spec);
  sim.Require(spec.max_order >= 0 && spec.max_order <= 6, "max_order", "must be in [0, 6]");
  sim.Require(spec.max_diffractions >= 0 && spec.max_diffractions <= 2, "max_diffractions",
              "must be 0, 1 or 2");
  sim.Require(spec.temperature_c > -50 && spec.temperature_c < 60, "temperature_c",
              "must be in (-50, 60) °C");
  sim.Require(spec.path_update_s > 0, "path_update_s", "must be positive");
  sim.Finish();
}

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& origin,
                       const std::filesystem::path& base_dir) {
  const YAML::Node root = LoadYamlText(text, origin);
  if (!root || root.IsNull()) throw InputError(origin + ": empty scenario");
  YamlMap top(root, origin, "");
  Scenario s;
  s.file = origin;
  s.name = top.String("name", std::filesystem::path(origin).stem().string());
  s.description = top.String("description", "");
  s.duration_s = top.Number("duration_s", s.duration_s);
  top.Require(s.duration_s > 0 && s.duration_s <= 3600, "duration_s",
              "must be in (0, 3600] seconds");
  s.seed = top.Unsigned("seed", s.seed);
  top.Require(top.Has("room") != top.Has("mesh"), "", "give exactly one of 'room' and 'mesh'");
  if (top.Has("room")) {
    s.room = ReadRoom(top.Map("room"));
  } else {
    ReadMeshFile(top, base_dir, &s);
  }
  ReadLocalizerMesh(top, &s);
  ReadSources(top, base_dir, &s);
  ReadRobot(top, &s);
  ReadSimulation(top, &s);
  ReadFrontEnd(top, &s);
  FinishSignalFrontEnd(&s);
  top.Finish();
  return s;
}

void ParseFrontEndSettings(const std::string& text, const std::string& origin, Scenario* s) {
  const YAML::Node root = LoadYamlText(text, origin);
  if (root && !root.IsNull()) {  // an empty file: every setting at its default
    YamlMap top(root, origin, "");
    ReadFrontEnd(top, s);
    top.Finish();
  }
  FinishSignalFrontEnd(s);
}

Scenario LoadScenario(const std::string& name_or_path) {
  if (IsBuiltinScenario(name_or_path)) return LoadBuiltinScenario(name_or_path);
  const std::filesystem::path path(name_or_path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    std::string names;
    for (const std::string& n : BuiltinScenarioNames()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(name_or_path +
                     ": no such scenario file or built-in scenario (built-in: " + names + ")");
  }
  return ParseScenario(ReadTextFile(path), path.string(), path.parent_path());
}

}  // namespace diffloc
