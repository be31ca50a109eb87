// The one place where scenario YAML becomes structs (DESIGN §7).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/free_space.h"
#include "core/ray_caster.h"
#include "core/text_file.h"
#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"
#include "sim/bands.h"

namespace diffloc {

// Defined in the generated builtin_scenarios.cpp (scenarios/builtin/*.yaml).
const std::vector<std::pair<std::string, std::string>>& BuiltinScenarioFiles();

const char* FrontEndName(FrontEndKind kind) {
  return kind == FrontEndKind::kSrpPhat ? "srp-phat" : "geometric";
}

double Scenario::SpeedOfSound() const { return diffloc::SpeedOfSound(simulation.temperature_c); }

PathOptions Scenario::MakePathOptions() const {
  PathOptions options;
  options.max_order = simulation.max_order;
  options.max_diffractions = simulation.max_diffractions;
  options.speed_of_sound = SpeedOfSound();
  return options;
}

std::optional<std::string> BuiltinScenarioText(const std::string& name) {
  for (const auto& [n, text] : BuiltinScenarioFiles())
    if (n == name) return text;
  return std::nullopt;
}

std::vector<std::string> BuiltinScenarioNames() {
  std::vector<std::string> names;
  for (const auto& [n, text] : BuiltinScenarioFiles()) names.push_back(n);
  return names;
}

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
  a.clap_period_s = m.Number("clap_period_s", a.clap_period_s);
  a.clap_burst_s = m.Number("clap_burst_s", a.clap_burst_s);
  a.clap_jitter_s = m.Number("clap_jitter_s", a.clap_jitter_s);
  a.start_s = m.Number("start_s", a.start_s);
  a.talk_min_s = m.Number("talk_min_s", a.talk_min_s);
  a.talk_max_s = m.Number("talk_max_s", a.talk_max_s);
  a.pause_min_s = m.Number("pause_min_s", a.pause_min_s);
  a.pause_max_s = m.Number("pause_max_s", a.pause_max_s);
  std::string why;
  m.Require(a.IsValid(&why), "", why);
  m.Finish();
  return a;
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

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& origin,
                       const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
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
    YamlMap mesh = top.Map("mesh");
    const std::string file = mesh.String("file", "");
    mesh.Require(!file.empty(), "file", "a mesh file is required");
    s.mesh_file =
        std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
    s.mesh_options.scale = mesh.Number("scale", 1.0);
    mesh.Require(s.mesh_options.scale > 0, "scale", "must be positive");
    s.mesh_options.up_axis = mesh.String("up", "z", {"z", "y"}) == "y" ? UpAxis::kY : UpAxis::kZ;
    s.mesh_default_material = mesh.String("material", s.mesh_default_material, MaterialNames());
    mesh.Require(std::filesystem::exists(s.mesh_file), "file",
                 "no such file: " + s.mesh_file.string());
    mesh.Finish();
  }

  {
    YamlMap lm = top.Map("localizer_mesh");
    s.localizer_mesh.reconstructed = lm.Boolean("reconstructed", s.room.has_value());
    lm.Require(!(s.localizer_mesh.reconstructed && !s.room), "reconstructed",
               "a reconstruction is made from a room description, not from a mesh file");
    ReconstructionOptions& r = s.localizer_mesh.reconstruction;
    r.grid_m = lm.Number("grid_m", r.grid_m);
    r.jitter_sigma_m = lm.Number("jitter_m", r.jitter_sigma_m);
    r.holes = lm.Integer("holes", r.holes);
    r.hole_radius_m = lm.Number("hole_radius_m", r.hole_radius_m);
    r.seed = lm.Unsigned("seed", s.seed);
    std::string why;
    lm.Require(r.IsValid(&why), "", why);
    lm.Finish();
  }

  {
    YamlMap src = top.Map("source");
    top.Require(top.Has("source"), "source", "a scenario needs a source");
    std::vector<std::string> signals = SignalClassNames();
    signals.push_back("wav");
    s.source.signal = src.String("signal", s.source.signal, signals);
    if (src.Has("level_db")) s.source.level_db = src.Number("level_db", 0);
    if (s.source.signal == "wav") {
      const std::string file = src.String("wav", "");
      src.Require(!file.empty(), "wav", "signal: wav needs the recording's file");
      s.source.wav =
          std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
      src.Require(std::filesystem::exists(s.source.wav), "wav",
                  "no such file: " + s.source.wav.string());
      src.Require(
          s.source.level_db.has_value(), "level_db",
          "a recording needs its level at 1 m (dB SPL): the file's digital level is not one");
    } else {
      src.Require(!src.Has("wav"), "wav", "only with signal: wav");
    }
    s.source.track = ReadTrack(src, "source");
    s.source.activity = ReadActivity(src.Map("activity"));
    src.Finish();
  }
  {
    YamlMap robot = top.Map("robot");
    top.Require(top.Has("robot"), "robot", "a scenario needs a robot");
    s.robot.track = ReadTrack(robot, "robot");
    robot.Finish();
  }
  {
    YamlMap sim = top.Map("simulation");
    SimulationSpec& spec = s.simulation;
    spec.max_order = sim.Integer("max_order", spec.max_order);
    sim.Require(spec.max_order >= 0 && spec.max_order <= 6, "max_order", "must be in [0, 6]");
    spec.max_diffractions = sim.Integer("max_diffractions", spec.max_diffractions);
    sim.Require(spec.max_diffractions >= 0 && spec.max_diffractions <= 2, "max_diffractions",
                "must be 0, 1 or 2");
    spec.temperature_c = sim.Number("temperature_c", spec.temperature_c);
    sim.Require(spec.temperature_c > -50 && spec.temperature_c < 60, "temperature_c",
                "must be in (-50, 60) °C");
    spec.path_update_s = sim.Number("path_update_s", spec.path_update_s);
    sim.Require(spec.path_update_s > 0, "path_update_s", "must be positive");
    sim.Finish();
  }
  // The front end's kind by its YAML name (the choices are checked by the reader).
  auto read_kind = [&](YamlMap& map, const std::string& key) {
    const std::string name = map.String(key, FrontEndName(s.frontend),
                                        {FrontEndName(FrontEndKind::kGeometric),
                                         FrontEndName(FrontEndKind::kSrpPhat)});
    return name == FrontEndName(FrontEndKind::kSrpPhat) ? FrontEndKind::kSrpPhat
                                                        : FrontEndKind::kGeometric;
  };
  if (top.IsScalar("frontend")) {
    s.frontend = read_kind(top, "frontend");
  } else {
    YamlMap fe = top.Map("frontend");
    s.frontend = read_kind(fe, "kind");
    const bool geometric = s.frontend == FrontEndKind::kGeometric;
    GeometricFrontEndOptions& g = s.geometric;
    g.hop_s = fe.Number("hop_s", g.hop_s);
    g.max_directions = fe.Integer("max_directions", g.max_directions);
    g.noise_level_db = fe.Number("noise_level_db", g.noise_level_db);
    // Keys of one kind only: given for the other, they would be silently ignored.
    for (const char* key : {"snr_threshold_db", "array_aperture_m", "spread_fraction",
                            "max_spread_deg", "max_frequency_hz", "level_fluctuation_db",
                            "max_suppression_deg", "spurious_rate", "spurious_max_energy",
                            "delays", "delay_noise_ms"})
      fe.Require(geometric || !fe.Has(key), key, "only for kind: geometric");
    for (const char* key : {"array", "audio", "srp"})
      fe.Require(!geometric || !fe.Has(key), key, "only for kind: srp-phat");
    g.snr_threshold_db = fe.Number("snr_threshold_db", g.snr_threshold_db);
    g.array_aperture_m = fe.Number("array_aperture_m", g.array_aperture_m);
    g.spread_fraction = fe.Number("spread_fraction", g.spread_fraction);
    g.max_spread_deg = fe.Number("max_spread_deg", g.max_spread_deg);
    g.max_frequency_hz = fe.Number("max_frequency_hz", g.max_frequency_hz);
    g.level_fluctuation_db = fe.Number("level_fluctuation_db", g.level_fluctuation_db);
    g.max_suppression_deg = fe.Number("max_suppression_deg", g.max_suppression_deg);
    g.spurious_rate = fe.Number("spurious_rate", g.spurious_rate);
    g.spurious_max_energy = fe.Number("spurious_max_energy", g.spurious_max_energy);
    g.delays = fe.Boolean("delays", g.delays);
    g.delay_noise_ms = fe.Number("delay_noise_ms", g.delay_noise_ms);
    std::string why;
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
      a.sample_rate_hz = audio.Number("sample_rate_hz", a.sample_rate_hz);
      a.filter_taps = audio.Integer("filter_taps", a.filter_taps);
      a.diffuse_tail = audio.Boolean("diffuse_tail", a.diffuse_tail);
      a.max_length_s = audio.Number("max_ir_length_s", a.max_length_s);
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
      o.frame = srp.Integer("frame", o.frame);
      o.grid_level = srp.Integer("grid_level", o.grid_level);
      o.min_frequency_hz = srp.Number("min_frequency_hz", o.min_frequency_hz);
      o.max_frequency_hz = srp.Number("max_frequency_hz", o.max_frequency_hz);
      o.interpolation = srp.Integer("interpolation", o.interpolation);
      o.suppression_samples = srp.Number("suppression_samples", o.suppression_samples);
      o.refine_radius_deg = srp.Number("refine_radius_deg", o.refine_radius_deg);
      o.refine_step_deg = srp.Number("refine_step_deg", o.refine_step_deg);
      srp.Require(o.max_frequency_hz <= 0.5 * sig.audio.sample_rate_hz, "max_frequency_hz",
                  "must not exceed half the sample rate");
      // onset: true | false, or a map of the onset front end's settings (given: on).
      OnsetOptions& on = sig.onset;
      if (srp.IsScalar("onset")) {
        on.enabled = srp.Boolean("onset", on.enabled);
      } else if (srp.Has("onset")) {
        YamlMap m = srp.Map("onset");
        on.enabled = m.Boolean("enabled", true);
        on.energy_window_ms = m.Number("energy_window_ms", on.energy_window_ms);
        on.energy_step_ms = m.Number("energy_step_ms", on.energy_step_ms);
        on.rise_db = m.Number("rise_db", on.rise_db);
        on.history_ms = m.Number("history_ms", on.history_ms);
        on.floor_margin_db = m.Number("floor_margin_db", on.floor_margin_db);
        on.min_gap_ms = m.Number("min_gap_ms", on.min_gap_ms);
        on.backtrack_db = m.Number("backtrack_db", on.backtrack_db);
        on.backtrack_ms = m.Number("backtrack_ms", on.backtrack_ms);
        on.frame = m.Integer("frame", on.frame);
        on.step = m.Integer("step", on.step);
        on.before_ms = m.Number("before_ms", on.before_ms);
        on.after_ms = m.Number("after_ms", on.after_ms);
        on.tukey_alpha = m.Number("tukey_alpha", on.tukey_alpha);
        on.min_frequency_hz = m.Number("min_frequency_hz", on.min_frequency_hz);
        on.max_frequency_hz = m.Number("max_frequency_hz", on.max_frequency_hz);
        on.threshold_factor = m.Number("threshold_factor", on.threshold_factor);
        on.noise_frames = m.Integer("noise_frames", on.noise_frames);
        on.rise_fraction = m.Number("rise_fraction", on.rise_fraction);
        on.max_arrivals = m.Integer("max_arrivals", on.max_arrivals);
        on.theta_merge_deg = m.Number("theta_merge_deg", on.theta_merge_deg);
        std::string onset_why;
        m.Require(on.IsValid(&onset_why), "", onset_why);
        m.Require(on.max_frequency_hz <= 0.5 * sig.audio.sample_rate_hz, "max_frequency_hz",
                  "must not exceed half the sample rate");
        m.Finish();
      }
      srp.Finish();
    }
    const double hop = g.hop_s * sig.audio.sample_rate_hz;
    fe.Require(geometric || std::abs(hop - std::round(hop)) < 1e-6, "hop_s",
               "must be a whole number of samples at the sample rate");
    fe.Finish();
  }
  {
    // The signal front end's hop is the shared hop in samples.
    SignalFrontEndSpec& sig = s.signal;
    sig.srp.hop =
        std::max(1, static_cast<int>(std::lround(s.geometric.hop_s * sig.audio.sample_rate_hz)));
    sig.srp.max_directions = s.geometric.max_directions;
    sig.audio.speed_of_sound = sig.srp.speed_of_sound = s.SpeedOfSound();
    std::string why;
    if (s.frontend == FrontEndKind::kSrpPhat && !sig.srp.IsValid(&why))
      throw InputError(s.file.string() + ": frontend.srp: " + why);
  }
  top.Finish();
  return s;
}

Scenario LoadScenario(const std::string& name_or_path) {
  if (auto text = BuiltinScenarioText(name_or_path))
    return ParseScenario(*text, "builtin:" + name_or_path, std::filesystem::current_path());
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

Mesh TrueMesh(const Scenario& s) {
  if (s.room) return BuildRoomMesh(*s.room);
  Mesh mesh = LoadMesh(s.mesh_file, s.mesh_options);
  ReplaceUnknownMaterials(&mesh.material_names, s.mesh_default_material);
  return mesh;
}

Mesh LocalizerMesh(const Scenario& s) {
  if (s.room && s.localizer_mesh.reconstructed)
    return BuildReconstructedRoomMesh(*s.room, s.localizer_mesh.reconstruction);
  return TrueMesh(s);
}

namespace {}  // namespace

void ValidateScenarioGeometry(const Scenario& s, const Mesh& true_mesh) {
  std::unique_ptr<RayCaster> caster;
  if (!s.room) caster = std::make_unique<RayCaster>(true_mesh);
  auto in_air = [&](const Vec3& p, double margin) {
    for (const Vec3& d : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0),
                          Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
      const Vec3 q = p + margin * d;
      if (s.room ? !s.room->InAir(q) : !InFreeSpace(*caster, q)) return false;
    }
    return true;
  };
  auto check = [&](const Track& track, const std::string& key, double margin) {
    const double end = std::max(track.Duration(), 0.0);
    for (double t = 0;; t += 0.05) {
      const double tt = std::min(t, end);
      const Vec3 p = track.At(tt);
      if (!in_air(p, margin)) {
        std::ostringstream msg;
        msg << s.file.string() << ": " << key << ": (" << p.x() << ", " << p.y() << ", " << p.z()
            << ") at t = " << tt << " s is not in the room's air (outside the room, inside an "
            << "obstacle, or closer than " << margin << " m to a surface)";
        throw InputError(msg.str());
      }
      if (tt >= end) break;
    }
  };
  check(s.source.track, s.source.track.IsStatic() ? "source.position" : "source.waypoints", 0.1);
  check(s.robot.track, s.robot.track.IsStatic() ? "robot.position" : "robot.waypoints", 0.05);
}

std::string ScenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  auto vec = [&](const Vec3& v) {
    out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
  };
  auto track = [&](const Track& t) {
    if (t.IsStatic()) {
      out << YAML::Key << "position" << YAML::Value;
      vec(t.waypoints.front());
    } else {
      out << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
      for (const Vec3& p : t.waypoints) vec(p);
      out << YAML::EndSeq << YAML::Key << "speed_mps" << YAML::Value << t.speed_mps;
    }
  };
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  if (!s.description.empty()) out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "duration_s" << YAML::Value << s.duration_s;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  if (s.room) {
    const BoxRoom& r = *s.room;
    out << YAML::Key << "room" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "size" << YAML::Value;
    vec(r.size);
    if (!r.footprint.empty()) {
      out << YAML::Key << "footprint" << YAML::Value << YAML::BeginSeq;
      for (const FloorRect& f : r.footprint)
        out << YAML::Flow << YAML::BeginSeq << f.x0 << f.y0 << f.x1 << f.y1 << YAML::EndSeq;
      out << YAML::EndSeq;
    }
    out << YAML::Key << "floor_material" << YAML::Value << r.floor_material;
    out << YAML::Key << "wall_material" << YAML::Value << r.wall_material;
    out << YAML::Key << "ceiling_material" << YAML::Value << r.ceiling_material;
    out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const BoxObstacle& o : r.obstacles) {
      out << YAML::BeginMap << YAML::Key << "center" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << o.center_xy.x() << o.center_xy.y() << YAML::EndSeq;
      out << YAML::Key << "size" << YAML::Value;
      vec(o.size);
      out << YAML::Key << "material" << YAML::Value << o.material << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  } else {
    out << YAML::Key << "mesh" << YAML::Value << YAML::BeginMap << YAML::Key << "file"
        << YAML::Value << s.mesh_file.string() << YAML::Key << "material" << YAML::Value
        << s.mesh_default_material << YAML::Key << "scale" << YAML::Value << s.mesh_options.scale
        << YAML::Key << "up" << YAML::Value << (s.mesh_options.up_axis == UpAxis::kY ? "y" : "z")
        << YAML::EndMap;
  }
  const ReconstructionOptions& rc = s.localizer_mesh.reconstruction;
  out << YAML::Key << "localizer_mesh" << YAML::Value << YAML::BeginMap << YAML::Key
      << "reconstructed" << YAML::Value << s.localizer_mesh.reconstructed << YAML::Key << "grid_m"
      << YAML::Value << rc.grid_m << YAML::Key << "jitter_m" << YAML::Value << rc.jitter_sigma_m
      << YAML::Key << "holes" << YAML::Value << rc.holes << YAML::Key << "hole_radius_m"
      << YAML::Value << rc.hole_radius_m << YAML::Key << "seed" << YAML::Value << rc.seed
      << YAML::EndMap;
  const ActivityOptions& a = s.source.activity;
  out << YAML::Key << "source" << YAML::Value << YAML::BeginMap << YAML::Key << "signal"
      << YAML::Value << s.source.signal;
  if (!s.source.wav.empty()) out << YAML::Key << "wav" << YAML::Value << s.source.wav.string();
  if (s.source.level_db) out << YAML::Key << "level_db" << YAML::Value << *s.source.level_db;
  track(s.source.track);
  out << YAML::Key << "activity" << YAML::Value << YAML::BeginMap << YAML::Key << "clap_period_s"
      << YAML::Value << a.clap_period_s << YAML::Key << "clap_burst_s" << YAML::Value
      << a.clap_burst_s << YAML::Key << "clap_jitter_s" << YAML::Value << a.clap_jitter_s
      << YAML::Key << "start_s" << YAML::Value << a.start_s << YAML::Key << "talk_min_s"
      << YAML::Value << a.talk_min_s << YAML::Key << "talk_max_s" << YAML::Value << a.talk_max_s
      << YAML::Key << "pause_min_s" << YAML::Value << a.pause_min_s << YAML::Key << "pause_max_s"
      << YAML::Value << a.pause_max_s << YAML::EndMap << YAML::EndMap;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  track(s.robot.track);
  out << YAML::EndMap;
  const SimulationSpec& sim = s.simulation;
  out << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap << YAML::Key << "max_order"
      << YAML::Value << sim.max_order << YAML::Key << "max_diffractions" << YAML::Value
      << sim.max_diffractions << YAML::Key << "temperature_c" << YAML::Value << sim.temperature_c
      << YAML::Key << "path_update_s" << YAML::Value << sim.path_update_s << YAML::EndMap;
  const GeometricFrontEndOptions& g = s.geometric;
  out << YAML::Key << "frontend" << YAML::Value << YAML::BeginMap << YAML::Key << "kind"
      << YAML::Value << FrontEndName(s.frontend) << YAML::Key << "hop_s" << YAML::Value << g.hop_s << YAML::Key
      << "max_directions" << YAML::Value << g.max_directions << YAML::Key << "noise_level_db"
      << YAML::Value << g.noise_level_db;
  if (s.frontend == FrontEndKind::kGeometric) {
    out << YAML::Key << "snr_threshold_db" << YAML::Value << g.snr_threshold_db << YAML::Key
        << "array_aperture_m" << YAML::Value << g.array_aperture_m << YAML::Key << "spread_fraction"
        << YAML::Value << g.spread_fraction << YAML::Key << "max_spread_deg" << YAML::Value
        << g.max_spread_deg << YAML::Key << "max_frequency_hz" << YAML::Value << g.max_frequency_hz
        << YAML::Key << "level_fluctuation_db" << YAML::Value << g.level_fluctuation_db << YAML::Key
        << "max_suppression_deg" << YAML::Value << g.max_suppression_deg << YAML::Key
        << "spurious_rate" << YAML::Value << g.spurious_rate << YAML::Key << "spurious_max_energy"
        << YAML::Value << g.spurious_max_energy << YAML::Key << "delays" << YAML::Value
        << g.delays << YAML::Key << "delay_noise_ms" << YAML::Value << g.delay_noise_ms;
  } else {
    const SignalFrontEndSpec& sig = s.signal;
    out << YAML::Key << "array" << YAML::Value << YAML::BeginMap << YAML::Key << "microphones"
        << YAML::Value << YAML::BeginSeq;
    for (const Vec3& p : sig.array.positions)
      out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << p.z() << YAML::EndSeq;
    out << YAML::EndSeq << YAML::EndMap;
    const ImpulseResponseOptions& a = sig.audio;
    out << YAML::Key << "audio" << YAML::Value << YAML::BeginMap << YAML::Key << "sample_rate_hz"
        << YAML::Value << a.sample_rate_hz << YAML::Key << "filter_taps" << YAML::Value
        << a.filter_taps << YAML::Key << "diffuse_tail" << YAML::Value << a.diffuse_tail
        << YAML::Key << "max_ir_length_s" << YAML::Value << a.max_length_s;
    if (sig.snr_db) out << YAML::Key << "snr_db" << YAML::Value << *sig.snr_db;
    out << YAML::EndMap;
    const SrpPhatOptions& o = sig.srp;
    out << YAML::Key << "srp" << YAML::Value << YAML::BeginMap << YAML::Key << "frame"
        << YAML::Value << o.frame << YAML::Key << "grid_level" << YAML::Value << o.grid_level
        << YAML::Key << "min_frequency_hz" << YAML::Value << o.min_frequency_hz << YAML::Key
        << "max_frequency_hz" << YAML::Value << o.max_frequency_hz << YAML::Key << "interpolation"
        << YAML::Value << o.interpolation << YAML::Key << "suppression_samples" << YAML::Value
        << o.suppression_samples << YAML::Key << "refine_radius_deg" << YAML::Value
        << o.refine_radius_deg << YAML::Key << "refine_step_deg" << YAML::Value << o.refine_step_deg;
    const OnsetOptions& on = sig.onset;
    if (on.enabled) {
      out << YAML::Key << "onset" << YAML::Value << YAML::BeginMap;
      const std::pair<const char*, double> numbers[] = {
          {"energy_window_ms", on.energy_window_ms}, {"energy_step_ms", on.energy_step_ms},
          {"rise_db", on.rise_db},                   {"history_ms", on.history_ms},
          {"floor_margin_db", on.floor_margin_db},   {"min_gap_ms", on.min_gap_ms},
          {"backtrack_db", on.backtrack_db},         {"backtrack_ms", on.backtrack_ms},
          {"before_ms", on.before_ms},               {"after_ms", on.after_ms},
          {"tukey_alpha", on.tukey_alpha},           {"min_frequency_hz", on.min_frequency_hz},
          {"max_frequency_hz", on.max_frequency_hz}, {"threshold_factor", on.threshold_factor},
          {"theta_merge_deg", on.theta_merge_deg},   {"rise_fraction", on.rise_fraction}};
      for (const auto& [key, value] : numbers) out << YAML::Key << key << YAML::Value << value;
      out << YAML::Key << "frame" << YAML::Value << on.frame << YAML::Key << "step" << YAML::Value
          << on.step << YAML::Key << "noise_frames" << YAML::Value << on.noise_frames << YAML::Key
          << "max_arrivals" << YAML::Value << on.max_arrivals << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace diffloc
