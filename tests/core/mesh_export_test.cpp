// Writing meshes (core/mesh_export.cpp): every format assimp writes loads back with the same
// triangles, only whole files appear, and an unknown extension is an input error.
#include "core/mesh_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/mesh_loader.h"
#include "scenarios/room_builder.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;

TEST(MeshExport, EachFormatLoadsBackWithTheSameTrianglesAndBounds) {
  const Mesh room = BuildRoomMesh(PaperRoom());
  const TempDir dir;
  for (const std::string ext : {".obj", ".ply", ".stl", ".glb"}) {
    const auto path = dir / ("room" + ext);
    ExportMesh(room, path);
    const Mesh back = LoadMesh(path);
    EXPECT_EQ(back.NumTriangles(), room.NumTriangles()) << ext;
    EXPECT_LT((back.Bounds().min() - room.Bounds().min()).norm(), 1e-5) << ext;
    EXPECT_LT((back.Bounds().max() - room.Bounds().max()).norm(), 1e-5) << ext;
  }
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 5);  // the four meshes and the OBJ's .mtl, no temporary folder
}

TEST(MeshExport, UnknownExtensionOrUnwritableFolderIsAnInputError) {
  const Mesh room = BuildRoomMesh(PaperRoom());
  const TempDir dir;
  try {
    ExportMesh(room, dir / "room.xyz");
    ADD_FAILURE() << "exported .xyz";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot export a mesh as"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "room.xyz"));
  EXPECT_THROW(ExportMesh(room, dir / "no" / "such" / "room.obj"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));  // no folder made on the way
}

}  // namespace
}  // namespace diffloc
