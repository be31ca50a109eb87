// Scenario structs back into YAML (DESIGN §7): every key written, defaults filled in, so that
// ParseScenario (scenario_yaml.cpp) reads the same scenario back. The plain keys of each struct
// come from the same table (scenario_keys.cpp) as the reader's.
#include <yaml-cpp/yaml.h>

#include "scenarios/scenario.h"
#include "scenarios/scenario_keys.h"

namespace diffloc {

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
      << "reconstructed" << YAML::Value << s.localizer_mesh.reconstructed;
  WriteKeys(out, ReconstructionKeys(), rc);
  out << YAML::Key << "seed" << YAML::Value << rc.seed << YAML::EndMap;
  const auto source = [&](const SourceSpec& src) {
    out << YAML::BeginMap << YAML::Key << "signal" << YAML::Value << src.signal;
    if (!src.wav.empty()) out << YAML::Key << "wav" << YAML::Value << src.wav.string();
    if (src.level_db) out << YAML::Key << "level_db" << YAML::Value << *src.level_db;
    track(src.track);
    out << YAML::Key << "activity" << YAML::Value << YAML::BeginMap;
    WriteKeys(out, ActivityKeys(), src.activity);
    out << YAML::EndMap << YAML::EndMap;
  };
  if (s.sources.size() == 1) {
    out << YAML::Key << "source" << YAML::Value;
    source(s.sources.front());
  } else {
    out << YAML::Key << "sources" << YAML::Value << YAML::BeginSeq;
    for (const SourceSpec& src : s.sources) source(src);
    out << YAML::EndSeq;
  }
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  track(s.robot.track);
  out << YAML::EndMap;
  out << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
  WriteKeys(out, SimulationKeys(), s.simulation);
  out << YAML::EndMap;
  const GeometricFrontEndOptions& g = s.geometric;
  out << YAML::Key << "frontend" << YAML::Value << YAML::BeginMap << YAML::Key << "kind"
      << YAML::Value << s.frontend;
  WriteKeys(out, SharedFrontEndKeys(), s.frontend_common);
  if (!s.HearsAudio()) {
    WriteKeys(out, GeometricFrontEndKeys(), g);
  } else {
    const SignalFrontEndSpec& sig = s.signal;
    out << YAML::Key << "array" << YAML::Value << YAML::BeginMap << YAML::Key << "microphones"
        << YAML::Value << YAML::BeginSeq;
    for (const Vec3& p : sig.array.positions)
      out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << p.z() << YAML::EndSeq;
    out << YAML::EndSeq << YAML::EndMap;
    out << YAML::Key << "audio" << YAML::Value << YAML::BeginMap;
    WriteKeys(out, AudioKeys(), sig.audio);
    if (sig.snr_db) out << YAML::Key << "snr_db" << YAML::Value << *sig.snr_db;
    out << YAML::EndMap;
    out << YAML::Key << "srp" << YAML::Value << YAML::BeginMap;
    WriteKeys(out, SrpKeys(), sig.srp);
    out << YAML::EndMap;
    if (s.frontend == "onset") {
      out << YAML::Key << "onset" << YAML::Value << YAML::BeginMap;
      WriteKeys(out, OnsetKeys(), sig.onset);
      out << YAML::EndMap;
    }
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace diffloc
