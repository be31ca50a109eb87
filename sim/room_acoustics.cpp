#include "sim/room_acoustics.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/materials.h"

namespace diffloc {

double EyringT60(double volume_m3, double surface_m2, double mean_absorption,
                 double speed_of_sound) {
  if (!(mean_absorption > 0)) return std::numeric_limits<double>::infinity();
  return 24.0 * std::log(10.0) * volume_m3 /
         (-speed_of_sound * surface_m2 * std::log1p(-mean_absorption));
}

RoomAcoustics ComputeRoomAcoustics(const Mesh& mesh, double speed_of_sound) {
  if (mesh.Empty()) throw InputError("room acoustics: the mesh has no triangles");
  std::vector<const Material*> materials;
  for (const std::string& name : mesh.material_names) {
    const Material* m = FindMaterial(name);
    if (!m) throw InputError("material '" + name + "' is not in the material table");
    materials.push_back(m);
  }
  RoomAcoustics r;
  double signed_volume = 0;
  BandArray absorbed{};
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t) {
    const double area = mesh.Area(t);
    r.surface_m2 += area;
    const Material* m = materials.empty() ? FindMaterial("plaster") : materials[mesh.material[t]];
    for (int b = 0; b < kNumBands; ++b) absorbed[b] += area * m->absorption[b];
    signed_volume -= mesh.Vertex(t, 0).dot(mesh.Vertex(t, 1).cross(mesh.Vertex(t, 2))) / 6.0;
  }
  r.volume_m3 = signed_volume;
  if (!(signed_volume > 0)) {
    r.volume_m3 = mesh.Bounds().volume();
    r.volume_from_bounds = true;
  }
  for (int b = 0; b < kNumBands; ++b) {
    r.mean_absorption[b] = absorbed[b] / r.surface_m2;
    r.t60_s[b] = EyringT60(r.volume_m3, r.surface_m2, r.mean_absorption[b], speed_of_sound);
  }
  return r;
}

}  // namespace diffloc
