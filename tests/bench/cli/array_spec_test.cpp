// The array named on the command line (bench/cli/array_spec.cpp): the cube and its side, a
// microphones file, and the errors naming the option or the file and line.
#include "bench/cli/array_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;
using testing::WriteText;

void ExpectBadArray(const std::string& array, const std::string& file, const std::string& what) {
  try {
    ArrayFromCommandLine(array, file);
    ADD_FAILURE() << "accepted '" << array << "' '" << file << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ArraySpec, CubeOfAnySideOrAMicrophonesFile) {
  EXPECT_NEAR(ArrayFromCommandLine("cube", "").Aperture(), 0.3 * std::sqrt(3.0), 1e-12);
  const MicArray small = ArrayFromCommandLine("cube:0.1", "");
  EXPECT_EQ(small.size(), 8);
  EXPECT_NEAR(small.Aperture(), 0.1 * std::sqrt(3.0), 1e-12);
  const TempDir dir;
  WriteText(dir / "mics.yaml", "microphones: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0.05]]\n");
  const MicArray file = ArrayFromCommandLine("", (dir / "mics.yaml").string());
  ASSERT_EQ(file.size(), 3);
  EXPECT_EQ(file.positions[2], Vec3(0, 0.1, 0.05));
}

TEST(ArraySpec, BadSpecificationsNameWhatIsWrong) {
  const TempDir dir;
  const std::string mics = (dir / "mics.yaml").string();
  ExpectBadArray("", "", "exactly one of");
  ExpectBadArray("cube", mics, "exactly one of");
  ExpectBadArray("sphere", "", "--array sphere: expected cube or cube:SIDE");
  ExpectBadArray("cube:0.3m", "", "SIDE must be a number of metres");
  ExpectBadArray("cube:9", "", "SIDE must be in [0.02, 5] m");
  WriteText(mics, "microphones: [[0, 0, 0], [0.005, 0, 0]]\n");
  ExpectBadArray("", mics, "closer than 1 cm");
  WriteText(mics, "mics: [[0, 0, 0]]\n");
  ExpectBadArray("", mics, mics + ":1");
  WriteText(mics, "microphones: [[0, 0, 0], [1, 0, 0]\n");
  ExpectBadArray("", mics, "not valid YAML");
  ExpectBadArray("", (dir / "none.yaml").string(), "none.yaml");
}

}  // namespace
}  // namespace diffloc
