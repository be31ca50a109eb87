// diffloc: the "which mesh" options shared by commands (--mesh FILE | --room NAME …).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/mesh_loader.h"

namespace diffloc {

struct MeshSourceArgs {
  std::string mesh_path;                // --mesh FILE
  std::string room;                     // --room NAME (built-in)
  bool reconstructed = false;           // --reconstructed: the room's reconstruction (DESIGN §5.4)
  std::uint64_t seed = 1;               // --seed for the reconstruction
  double scale = 1.0;                   // --scale
  std::string up = "z";                 // --up z|y
  std::optional<std::string> interior;  // --interior x,y,z
};

// Adds the options to `sub`. With `positional`, a bare FILE argument stands for --mesh.
void AddMeshSourceOptions(CLI::App* sub, MeshSourceArgs* args, bool positional);

// The mesh the options name, and a description of where it came from. Without --interior, says
// on *notes (when given) which point in the air oriented the normals, or that the mesh was taken
// as obstacles in free space. Throws InputError.
Mesh ResolveMesh(const MeshSourceArgs& args, MeshLoadSummary* summary, std::string* description,
                 std::ostream* notes = nullptr);

// What a mesh's size says about its units. diffloc works in metres; a room tens of metres across
// or more is more likely in centimetres or millimetres. Returns a note ("" when the size looks
// like metres) naming `path`, its size and the --scale that would make it metres. With
// `fail_when_unusable`, a mesh more than kMaxMeshExtentM across is an InputError with that text
// instead (the localizer's grids and length budgets are for rooms and buildings).
inline constexpr double kLargeMeshExtentM = 50.0, kMaxMeshExtentM = 1000.0;
std::string MeshUnitsNote(const Mesh& mesh, const std::string& path, bool fail_when_unusable);

// A note for a mesh in which no wedge was found: the likely causes.
std::string NoWedgesNote(double theta_W_deg);

// Parses "x,y,z" (finite numbers). Throws InputError naming `what`.
Vec3 ParseVec3(const std::string& text, const std::string& what);

}  // namespace diffloc
