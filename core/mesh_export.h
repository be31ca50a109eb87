// diffloc: writing a mesh with assimp's exporters (OBJ, PLY, STL, glTF, …).
#pragma once

#include <filesystem>

#include "core/mesh.h"

namespace diffloc {

// Writes `mesh` to `path` in the format its extension names (.obj, .ply, .stl, .glb, .gltf, …),
// one assimp mesh per material so that material names survive. Files are written in a temporary
// folder beside `path` and moved into place only when complete (OBJ also writes its .mtl).
// Throws InputError for an unknown extension, a folder that does not exist or cannot be written.
void ExportMesh(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace diffloc
