// The "which mesh" options (bench/cli/mesh_source.cpp): a built-in room or its reconstruction,
// the interior point, and "x,y,z" parsing with its errors.
#include "bench/cli/mesh_source.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/error.h"
#include "core/mesh_loader.h"
#include "core/wedge.h"

namespace diffloc {
namespace {

TEST(MeshSource, BuiltInRoomAndItsReconstructionKeepTheEightWedges) {
  MeshSourceArgs args;
  args.room = "paper";
  MeshLoadSummary summary;
  std::string description;
  const Mesh room = ResolveMesh(args, &summary, &description);
  EXPECT_EQ(ExtractWedges(room, {}).size(), 8u);
  EXPECT_NE(description.find("paper"), std::string::npos) << description;
  args.reconstructed = true;
  const Mesh scan = ResolveMesh(args, &summary, &description);
  EXPECT_GT(scan.NumTriangles(), 10 * room.NumTriangles());
  EXPECT_EQ(ExtractWedges(scan, {}).size(), 8u);
  args.room = "no-such-room";
  EXPECT_THROW(ResolveMesh(args, &summary, &description), InputError);
}

TEST(MeshSource, ParseVec3ReadsThreeFiniteNumbers) {
  EXPECT_EQ(ParseVec3("1,-2.5,3e-1", "--pose"), Vec3(1, -2.5, 0.3));
  for (const auto& [text, what] :
       std::vector<std::pair<std::string, std::string>>{{"1,2", "expected x,y,z"},
                                                        {"1,2,3,4", "expected x,y,z"},
                                                        {"1,2,3,", "expected x,y,z"},
                                                        {"1,a,3", "'a' is not a number"},
                                                        {"1,2m,3", "'2m' is not a number"},
                                                        {"1,inf,3", "'inf' is not finite"}}) {
    try {
      ParseVec3(text, "--pose");
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--pose: " + what), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace diffloc
