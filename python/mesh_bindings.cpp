// diffloc's Python module: meshes, their wedges and the propagation paths between two points.
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/materials.h"
#include "core/mesh_export.h"
#include "core/mesh_loader.h"
#include "core/propagation_paths.h"
#include "core/wedge.h"
#include "python/bindings.h"

namespace diffloc::python {
namespace {

// One wedge as a numpy record (core/wedge.h has the frame's definition).
struct WedgeRecord {
  double a[3], b[3], e_z[3], n1[3], n2[3];
  double theta_w, n, length_m;
  int pieces;
};

void Copy3(const Vec3& v, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

py::array_t<WedgeRecord> WedgeArray(const std::vector<Wedge>& wedges) {
  py::array_t<WedgeRecord> out(static_cast<py::ssize_t>(wedges.size()));
  auto rows = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < wedges.size(); ++i) {
    const Wedge& w = wedges[i];
    WedgeRecord& r = rows(static_cast<py::ssize_t>(i));
    Copy3(w.a, r.a);
    Copy3(w.b, r.b);
    Copy3(w.e_z, r.e_z);
    Copy3(w.n1, r.n1);
    Copy3(w.n2, r.n2);
    r.theta_w = w.theta_w;
    r.n = w.n;
    r.length_m = w.Length();
    r.pieces = w.num_pieces;
  }
  return out;
}

Mesh LoadMeshFromPython(const std::string& path, double scale, const std::string& up,
                        const py::object& interior) {
  MeshLoadOptions options;
  options.scale = scale;
  if (up != "z" && up != "y") throw InputError("up: '" + up + "' is not z or y");
  options.up_axis = up == "y" ? UpAxis::kY : UpAxis::kZ;
  if (!interior.is_none()) options.orientation.interior_point = ToVec3(interior, "interior");
  std::string why;
  if (!options.IsValid(&why)) throw InputError("scale: " + why);
  py::gil_scoped_release release;
  return LoadMesh(path, options);
}

py::dict PathRecord(const PropagationPath& p) {
  py::dict d;
  d["kind"] = p.kind;
  d["order"] = p.order;
  d["reflections"] = p.reflections;
  d["diffractions"] = p.diffractions;
  double* points = nullptr;
  py::array_t<double> point_array = NewMatrix(p.points.size(), 3, &points);
  for (std::size_t i = 0; i < p.points.size(); ++i) Copy3(p.points[i], points + 3 * i);
  d["points"] = point_array;
  d["length_m"] = p.length_m;
  d["delay_s"] = p.delay_s;
  d["direction"] = py::array_t<double>(3, p.arrival_dir.data());
  py::array_t<std::complex<double>> gain(kNumBands, p.gain.data());
  d["gain"] = gain;
  const BandArray db = p.GainDb();
  d["gain_db"] = py::array_t<double>(kNumBands, db.data());
  return d;
}

}  // namespace

void BindMesh(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(WedgeRecord, a, b, e_z, n1, n2, theta_w, n, length_m, pieces);
  m.attr("bands_hz") = py::array_t<double>(kNumBands, kBandCentresHz.data());

  py::class_<Mesh>(m, "Mesh", "A triangle mesh of a room, normals into the air (metres, z up).")
      .def_static("load", &LoadMeshFromPython, py::arg("path"), py::arg("scale") = 1.0,
                  py::arg("up") = "z", py::arg("interior") = py::none(),
                  "Loads any file assimp reads, scaled to metres and turned z-up; `interior`, a "
                  "point in the room's air, orients the normals (searched for when None). "
                  "ValueError names the file and what is wrong.")
      .def_property_readonly("vertices",
                             [](const Mesh& mesh) {
                               double* data = nullptr;
                               py::array_t<double> out = NewMatrix(mesh.vertices.size(), 3, &data);
                               for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
                                 Copy3(mesh.vertices[i], data + 3 * i);
                               return out;
                             })
      .def_property_readonly(
          "triangles",
          [](const Mesh& mesh) {
            py::array_t<int> out({static_cast<py::ssize_t>(mesh.NumTriangles()), py::ssize_t{3}});
            auto t = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < mesh.NumTriangles(); ++i)
              for (int c = 0; c < 3; ++c) t(static_cast<py::ssize_t>(i), c) = mesh.triangles[i][c];
            return out;
          })
      .def(
          "save",
          [](const Mesh& mesh, const std::string& path) {
            py::gil_scoped_release release;
            ExportMesh(mesh, path);
          },
          py::arg("path"),
          "Writes the mesh in the format its extension names (.ply, .obj, .stl, .glb, …), "
          "atomically; ValueError for an unknown extension or a folder that cannot be written.")
      .def_readonly("material_names", &Mesh::material_names)
      .def("__len__", &Mesh::NumTriangles)
      .def(
          "wedges",
          [](const Mesh& mesh, double min_length_m) {
            WedgeOptions options;
            options.min_length_m = min_length_m;
            std::string why;
            if (!options.IsValid(&why)) throw InputError("min_length_m: " + why);
            std::vector<Wedge> wedges;
            {
              py::gil_scoped_release release;
              wedges = ExtractWedges(mesh, options);
            }
            return WedgeArray(wedges);
          },
          py::arg("min_length_m") = WedgeOptions{}.min_length_m,
          "The wedges (convex edges where sound diffracts) as a structured array: ends a, b, "
          "edge direction e_z, face normals n1, n2, interior angle theta_w, UTD's n, length_m "
          "and the number of mesh edges merged into each.");

  m.def(
      "paths",
      [](const Mesh& mesh, const py::object& source, const py::object& receiver, int max_order,
         int max_diffractions, std::optional<double> surface_tolerance_m,
         const std::string& material, double speed_of_sound) {
        const Vec3 s = ToVec3(source, "source"), r = ToVec3(receiver, "receiver");
        PathOptions options;
        options.max_order = max_order;
        options.max_diffractions = max_diffractions;
        options.speed_of_sound = speed_of_sound;
        if (surface_tolerance_m) options.surface_tolerance_m = *surface_tolerance_m;
        std::string why;
        if (!options.IsValid(&why)) throw InputError("paths: " + why);
        if (!FindMaterial(material))
          throw InputError("material: '" + material + "' is not in the material table");
        std::vector<PropagationPath> found;
        {
          py::gil_scoped_release release;
          Mesh named = mesh;
          ReplaceUnknownMaterials(&named.material_names, material);
          found = PathFinder(named, options).Find(s, r);
        }
        py::list out;
        for (const PropagationPath& p : found) out.append(PathRecord(p));
        return out;
      },
      py::arg("mesh"), py::arg("source"), py::arg("receiver"), py::arg("max_order") = 3,
      py::arg("max_diffractions") = 2, py::arg("surface_tolerance_m") = py::none(),
      py::arg("material") = "plaster", py::arg("speed_of_sound") = kDefaultSpeedOfSound,
      "Every propagation path (image sources + UTD, DESIGN §6.1) from source to receiver, as "
      "`diffloc paths` finds them: dicts with kind, order, points (K × 3), length_m, delay_s, "
      "direction (unit, from the receiver towards the sound), gain (complex, per band of "
      "bands_hz, for a unit point source) and gain_db. Surfaces whose material is not in the "
      "table are `material`; surface_tolerance_m (e.g. 0.03) fits a noisy mesh's reflectors.");
}

}  // namespace diffloc::python
