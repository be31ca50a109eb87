// `diffloc doa` on an array larger than the onset front end's default frame allows: the frame
// follows the array's aperture instead of failing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/odas_reader.h"
#include "core/text_file.h"
#include "sim/wav_writer.h"
#include "tests/bench/cli/cli_test_util.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::CliResult;
using testing::RunDiffloc;

TEST(DoaCommand, AHalfMetreCubeGetsLongerOnsetFramesAndFindsTheClaps) {
  // The 0.5 m cube's largest delay is 40.4 samples at 16 kHz: the default 64-sample frame is
  // less than twice it, 128 is the next power of two.
  const MicArray array = MicArray::Cube(0.5);
  const Vec3 from = Vec3(0.5, 0.8, 0.3).normalized();
  const testing::TempDir dir;
  WriteMultichannelWav(dir / "rec.wav", testing::TwoClapRecording(array, from, 16000), 16000);
  const CliResult r = RunDiffloc({"doa", "--audio", (dir / "rec.wav").string(), "--array",
                                  "cube:0.5", "--onset", "--out", (dir / "obs.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("onset frames of 128 samples (default 64)"), std::string::npos) << r.err;
  int onsets = 0;
  for (const OdasHop& h : ParseOdasSsl(ReadTextFile(dir / "obs.json"), "obs.json")) {
    if (h.directions.empty() || !h.directions.front().delay_ms) continue;
    ++onsets;
    const double angle = std::acos(std::clamp(h.directions.front().direction.dot(from), -1.0, 1.0));
    EXPECT_LT(angle * 180 / std::numbers::pi, 4.0) << "onset at hop " << h.time_stamp;
  }
  EXPECT_EQ(onsets, 2);
  // The 0.3 m cube keeps the default frame and says nothing about it.
  WriteMultichannelWav(dir / "small.wav",
                       testing::TwoClapRecording(MicArray::Cube(0.3), from, 16000), 16000);
  const CliResult small = RunDiffloc({"doa", "--audio", (dir / "small.wav").string(), "--array",
                                      "cube", "--onset", "--out", (dir / "o2.json").string()});
  ASSERT_EQ(small.code, 0) << small.err;
  EXPECT_EQ(small.err.find("onset frames of"), std::string::npos) << small.err;
}

}  // namespace
}  // namespace diffloc
