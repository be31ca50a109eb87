#include "bench/cli/mesh_source.h"

#include "core/statistics.h"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/mesh_topology.h"
#include "core/string_format.h"
#include "scenarios/room_builder.h"

namespace diffloc {

void AddMeshSourceOptions(CLI::App* sub, MeshSourceArgs* args, bool positional) {
  CLI::Option* mesh =
      positional
          ? sub->add_option("--mesh,file", args->mesh_path, "Mesh file (any format assimp reads)")
          : sub->add_option("--mesh", args->mesh_path, "Mesh file (any format assimp reads)");
  std::string rooms;
  for (const std::string& n : BuiltinRoomNames()) rooms += (rooms.empty() ? "" : ", ") + n;
  CLI::Option* room = sub->add_option("--room", args->room, "Built-in room: " + rooms);
  mesh->excludes(room);
  sub->add_flag("--reconstructed", args->reconstructed,
                "With --room: the reconstructed (re-tessellated, jittered) variant");
  sub->add_option("--seed", args->seed, "Seed of the reconstruction")->capture_default_str();
  sub->add_option("--scale", args->scale, "Scale applied to the mesh file's coordinates")
      ->capture_default_str();
  sub->add_option("--up", args->up, "The mesh file's up axis")
      ->check(CLI::IsMember({"z", "y"}))
      ->capture_default_str();
  sub->add_option("--interior", args->interior,
                  "A point in the air, x,y,z (orients normals of open scans)");
}

Vec3 ParseVec3(const std::string& text, const std::string& what) {
  const std::vector<std::string> parts = SplitFields(text);
  if (parts.size() != 3) throw InputError(what + ": expected x,y,z, got '" + text + "'");
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = CsvNumber(parts[k], "", what);
  return v;
}

std::string NoWedgesNote(double theta_W_deg) {
  std::ostringstream msg;
  msg << "diffloc: note: no wedges: no convex edge is sharper than theta_W = " << theta_W_deg
      << " deg as the normals face. An empty room's corners are concave (no wedge is right); "
         "otherwise the normals may face into the solids: give --interior x,y,z, a point in the "
         "air\n";
  return msg.str();
}

Mesh ResolveMesh(const MeshSourceArgs& args, MeshLoadSummary* summary, std::string* description,
                 std::ostream* notes) {
  if (args.mesh_path.empty() == args.room.empty())
    throw InputError("give exactly one of --mesh FILE and --room NAME");
  std::optional<Vec3> interior;
  if (args.interior) interior = ParseVec3(*args.interior, "--interior");
  if (!args.room.empty()) {
    std::optional<BoxRoom> room = BuiltinRoom(args.room);
    if (!room) throw InputError("--room: unknown room '" + args.room + "'");
    ReconstructionOptions recon;
    recon.seed = args.seed;
    Mesh mesh =
        args.reconstructed ? BuildReconstructedRoomMesh(*room, recon) : BuildRoomMesh(*room);
    if (summary) {
      summary->triangles_in_file = mesh.NumTriangles();
      SummarizeTopology(mesh, summary);
    }
    if (description)
      *description =
          "built-in room '" + args.room + "'" +
          (args.reconstructed ? " (reconstructed, seed " + std::to_string(args.seed) + ")" : "");
    return mesh;
  }
  MeshLoadOptions options;
  options.scale = args.scale;
  options.up_axis = args.up == "y" ? UpAxis::kY : UpAxis::kZ;
  options.orientation.interior_point = interior;
  if (description) *description = args.mesh_path;
  MeshLoadSummary local;
  if (!summary) summary = &local;
  Mesh mesh = LoadMesh(args.mesh_path, options, summary);
  if (notes) *notes << MeshUnitsNote(mesh, args.mesh_path, false);
  if (notes && summary->orientation.chosen_interior) {
    const Vec3& p = *summary->orientation.chosen_interior;
    std::string point = StringPrintf("(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
    if (summary->orientation.free_space) {
      *notes << "diffloc: note: " << args.mesh_path
             << ": no room encloses the mesh; its closed parts are taken as obstacles in free "
                "space (seen from "
             << point << "; --interior x,y,z to say otherwise)\n";
    } else {
      *notes << "diffloc: note: " << args.mesh_path << ": normals oriented into the air seen from "
             << point << ", a point found in it (--interior x,y,z to choose another)\n";
    }
  }
  return mesh;
}

std::string MeshUnitsNote(const Mesh& mesh, const std::string& path, bool fail_when_unusable) {
  if (mesh.triangles.empty()) return "";
  const Vec3 size = mesh.Bounds().sizes();
  const double extent = size.maxCoeff();
  if (!(extent > kLargeMeshExtentM)) return "";
  std::string text = StringPrintf("%.1f x %.1f x %.1f", size.x(), size.y(), size.z());
  // The scale that brings the largest extent to room size: millimetres, else centimetres.
  const char* hint = extent / 1000.0 >= 1.0 ? "--scale 0.001 if it is in millimetres"
                                            : "--scale 0.01 if it is in centimetres";
  const std::string message = path + ": the mesh is " + text + " m (read as metres); " + hint;
  if (fail_when_unusable && extent > kMaxMeshExtentM)
    throw InputError(message + " (the localizer takes meshes up to " +
                     FormatNumber(kMaxMeshExtentM, "%.0f") + " m across)");
  return "diffloc: note: " + message + "\n";
}

}  // namespace diffloc
