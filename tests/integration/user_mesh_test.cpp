// The meshes users bring (issue 13): an OBJ of the paper room written by another program (no .mtl,
// the box open at the bottom), a lone closed box, absurd coordinates — with no flags given.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "bench/cli/cli.h"
#include "core/error.h"
#include "core/mesh_loader.h"
#include "core/ray_caster.h"
#include "core/wedge.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

// An axis-aligned box as OBJ text: 8 vertices from `first` (1-based), 12 or (no bottom) 10
// triangles, wound outwards, or inwards for a room's shell.
std::string BoxObj(const Vec3& lo, const Vec3& hi, int first, bool bottom, bool inward) {
  std::ostringstream o;
  for (int k = 0; k < 8; ++k)
    o << "v " << ((k & 1) ^ ((k >> 1) & 1) ? hi.x() : lo.x()) << " " << (k & 2 ? hi.y() : lo.y())
      << " " << (k & 4 ? hi.z() : lo.z()) << "\n";
  // Vertex order: 0 (lo), 1 (x), 2 (x, y), 3 (y), then the same at hi.z.
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (int f = bottom ? 0 : 2; f < 12; ++f) {
    const int a = faces[f][0], b = inward ? faces[f][2] : faces[f][1],
              c = inward ? faces[f][1] : faces[f][2];
    o << "f " << first + a << " " << first + b << " " << first + c << "\n";
  }
  return o.str();
}

int Diffloc(std::vector<std::string> args, std::string* out, std::string* err) {
  args.insert(args.begin(), "diffloc");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream o, e;
  const int code = RunCli(static_cast<int>(argv.size()), argv.data(), o, e);
  *out = o.str();
  *err = e.str();
  return code;
}

TEST(UserMesh, PaperRoomObjWithoutMtlAndALoneBoxNeedNoFlags) {
  testing::TempDir dir;
  testing::WriteText(dir / "paper.obj",
                     BoxObj({0, 0, 0}, {7, 7, 3}, 1, true, true) +
                         BoxObj({2.7, 3.1, 0}, {4.3, 3.9, 2}, 9, /*bottom=*/false, false));
  testing::WriteText(dir / "box.obj", BoxObj({0, 0, 0}, {1.6, 0.8, 2}, 1, true, false));
  std::string out, err;
  ASSERT_EQ(Diffloc({"wedges", "--mesh", (dir / "paper.obj").string()}, &out, &err), 0) << err;
  EXPECT_EQ(out.rfind("8 wedges", 0), 0u) << out;
  EXPECT_NE(err.find("a point found in it"), std::string::npos) << err;
  ASSERT_EQ(Diffloc({"wedges", "--mesh", (dir / "box.obj").string()}, &out, &err), 0) << err;
  EXPECT_EQ(out.rfind("12 wedges", 0), 0u) << out;
  EXPECT_NE(err.find("obstacles in free space"), std::string::npos) << err;
  // The paper room's box, seen from inside it, is what the old default did: with --interior in
  // the box the user gets what they asked for, and a note on why there are no wedges.
  ASSERT_EQ(Diffloc({"wedges", "--mesh", (dir / "paper.obj").string(), "--interior", "3.5,3.5,1"},
                    &out, &err),
            0);
  EXPECT_EQ(out.rfind("0 wedges", 0), 0u) << out;
  EXPECT_NE(err.find("no wedges"), std::string::npos) << err;
  // paths on the OBJ without .mtl: assimp's "DefaultMaterial" becomes plaster, with a note.
  ASSERT_EQ(Diffloc({"paths", "--mesh", (dir / "paper.obj").string(), "--source", "3.5,5.4,1.2",
                     "--receiver", "3.5,1.4,0.6"},
                    &out, &err),
            0)
      << err;
  EXPECT_NE(out.find(" paths (max order 3"), std::string::npos);
  EXPECT_NE(err.find("'DefaultMaterial'"), std::string::npos) << err;
  EXPECT_NE(err.find("known: concrete"), std::string::npos) << err;
  EXPECT_EQ(Diffloc({"paths", "--mesh", (dir / "paper.obj").string(), "--source", "3.5,5.4,1.2",
                     "--receiver", "3.5,1.4,0.6", "--material", "wool"},
                    &out, &err),
            2);
  EXPECT_NE(err.find("--material: 'wool'"), std::string::npos) << err;
}

// A binary STL with one vertex at 5 × 10³⁶ m once aborted inside Embree; now it is bad input.
TEST(UserMesh, AbsurdCoordinatesAreAnInputError) {
  testing::TempDir dir;
  std::string stl(80, '\0');
  const std::uint32_t count = 1;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 5e36f, 1, 0};
  stl.append(reinterpret_cast<const char*>(tri), sizeof tri);
  stl.append(2, '\0');
  testing::WriteText(dir / "far.stl", stl);
  try {
    LoadMesh(dir / "far.stl");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond the 100000 m"), std::string::npos) << e.what();
  }
  std::string out, err;
  EXPECT_EQ(Diffloc({"mesh-info", (dir / "far.stl").string()}, &out, &err), 2);
  // And no ray with an absurd origin reaches Embree.
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  mesh.ComputeNormals();
  const RayCaster caster(mesh);
  EXPECT_FALSE(caster.ClosestHit({Vec3(0.2, 0.2, 5e36), Vec3(0, 0, -1)}));
  EXPECT_TRUE(caster.ClosestHit({Vec3(0.2, 0.2, 1), Vec3(0, 0, -1)}));
}

}  // namespace
}  // namespace diffloc
