// The scenario's model: its meshes, the geometric checks (DESIGN §7). Reading
// and writing its YAML is scenario_yaml.cpp's.
#include <memory>
#include <sstream>

#include "core/bands.h"
#include "core/error.h"
#include "core/free_space.h"
#include "core/ray_caster.h"
#include "scenarios/scenario.h"

namespace diffloc {

double Scenario::SpeedOfSound() const { return diffloc::SpeedOfSound(simulation.temperature_c); }

bool Scenario::HearsAudio() const {
  const FrontEndType* type = FindFrontEndType(frontend);
  return type && type->input == FrontEndInput::kAudio;
}

FrontEndContext Scenario::MakeFrontEndContext(const std::vector<SignalClass>& sources) const {
  FrontEndContext c;
  c.common = frontend_common;
  c.speed_of_sound = SpeedOfSound();
  c.geometric = geometric;
  c.sources = sources;
  c.array = signal.array;
  c.sample_rate_hz = signal.audio.sample_rate_hz;
  c.srp = signal.srp;
  c.onset = signal.onset;
  return c;
}

PathOptions Scenario::MakePathOptions() const {
  PathOptions options;
  options.max_order = simulation.max_order;
  options.max_diffractions = simulation.max_diffractions;
  options.speed_of_sound = SpeedOfSound();
  return options;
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
  for (std::size_t k = 0; k < s.sources.size(); ++k) {
    const Track& track = s.sources[k].track;
    const std::string key = s.sources.size() == 1 ? "source" : "sources[" + std::to_string(k) + "]";
    check(track, key + (track.IsStatic() ? ".position" : ".waypoints"), 0.1);
  }
  check(s.robot.track, s.robot.track.IsStatic() ? "robot.position" : "robot.waypoints", 0.05);
}

}  // namespace diffloc
