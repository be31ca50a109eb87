// Loading meshes with assimp: OBJ and PLY round trips with materials, scale and up axis, and
// bad files named with their problem.
#include "core/mesh_loader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/mesh_export.h"
#include "core/mesh_topology.h"
#include "core/wedge.h"
#include "scenarios/room_builder.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;
using testing::WriteText;

TEST(LoadMesh, RoundTripsThroughObjAndPlyWithMaterials) {
  TempDir dir;
  const Mesh room = BuildRoomMesh(PaperRoom());
  for (const char* name : {"room.obj", "room.ply", "room.stl", "room.glb"}) {
    SCOPED_TRACE(name);
    ExportMesh(room, dir / name);
    MeshLoadSummary summary;
    const Mesh loaded = LoadMesh(dir / name, {}, &summary);
    EXPECT_EQ(loaded.NumTriangles(), room.NumTriangles());
    EXPECT_TRUE(summary.closed);
    EXPECT_EQ(summary.components, 1);
    EXPECT_EQ(ExtractWedges(loaded).size(), 8u);
    EXPECT_TRUE(loaded.Bounds().isApprox(room.Bounds(), 1e-6));
  }
  // OBJ keeps material names (through its .mtl).
  const Mesh obj = LoadMesh(dir / "room.obj");
  EXPECT_NE(std::find(obj.material_names.begin(), obj.material_names.end(), "furniture"),
            obj.material_names.end());
  // No temporary files are left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".diffloc-export"), std::string::npos);
}

TEST(LoadMesh, AppliesScaleAndUpAxis) {
  TempDir dir;
  // A right triangle in the x-y plane of a y-up file: its "up" is y.
  WriteText(dir / "tri.obj", "v 0 0 0\nv 2 0 0\nv 0 4 0\nf 1 2 3\n");
  MeshLoadOptions options;
  options.scale = 0.5;
  options.up_axis = UpAxis::kY;
  options.orient_normals = false;
  const Mesh mesh = LoadMesh(dir / "tri.obj", options);
  const Box3 box = mesh.Bounds();
  EXPECT_NEAR(box.max().x(), 1.0, 1e-9);
  EXPECT_NEAR(box.max().z(), 2.0, 1e-9);  // y became z
  EXPECT_NEAR(box.sizes().y(), 0.0, 1e-9);
}

TEST(LoadMesh, RejectsInvalidOptions) {
  MeshLoadOptions options;
  options.scale = -1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("scale"), std::string::npos);
  EXPECT_THROW(LoadMesh("whatever.obj", options), InputError);
}

// Each bad file must raise InputError whose message names the file and the problem.
void ExpectBadMesh(const std::filesystem::path& path, const std::string& problem) {
  try {
    LoadMesh(path);
    ADD_FAILURE() << path << " loaded";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
}

TEST(LoadMesh, RejectsBadFilesWithClearMessages) {
  TempDir dir;
  ExpectBadMesh(dir / "missing.obj", "no such file");
  WriteText(dir / "empty.ply", "");
  ExpectBadMesh(dir / "empty.ply", "empty file");

  const Mesh room = BuildRoomMesh(PaperRoom());
  ExportMesh(room, dir / "full.ply");
  ExportMesh(room, dir / "full.stl");
  const std::string ply = testing::ReadText(dir / "full.ply");
  const std::string stl = testing::ReadText(dir / "full.stl");
  WriteText(dir / "truncated.ply", ply.substr(0, ply.size() / 2));
  ExpectBadMesh(dir / "truncated.ply", "truncated binary PLY");
  WriteText(dir / "truncated.stl", stl.substr(0, stl.size() - 30));
  ExpectBadMesh(dir / "truncated.stl", "truncated binary STL");
  WriteText(dir / "header_only.ply", ply.substr(0, 40));
  ExpectBadMesh(dir / "header_only.ply", "truncated PLY header");

  std::mt19937 rng(7);
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xFF);
  for (const char* name : {"noise.bin", "noise.ply", "noise.glb"}) {
    WriteText(dir / name, noise);
    EXPECT_THROW(LoadMesh(dir / name), InputError) << name;
  }

  WriteText(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_THROW(LoadMesh(dir / "points.obj"), InputError);
  WriteText(dir / "degenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  ExpectBadMesh(dir / "degenerate.obj", "no triangles");
  WriteText(dir / "nan.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n");
  ExpectBadMesh(dir / "nan.ply", "non-finite");
}

}  // namespace
}  // namespace diffloc
