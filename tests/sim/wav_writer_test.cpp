// Writing the array's recording (sim/wav_writer.cpp): 32-bit float WAV that libsndfile reads
// back sample for sample, and channels of different lengths refused.
#include "sim/wav_writer.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;

TEST(WavWriter, FloatSamplesReadBackExactly) {
  const TempDir dir;
  const Channels channels = {{0.5, -0.25, 0.125, 2.0}, {-1.5, 0.0, 0.75, -0.0625}};
  WriteMultichannelWav(dir / "a.wav", channels, 16000);
  SF_INFO info{};
  SNDFILE* f = sf_open((dir / "a.wav").string().c_str(), SFM_READ, &info);
  ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
  EXPECT_EQ(info.samplerate, 16000);
  EXPECT_EQ(info.channels, 2);
  EXPECT_EQ(info.frames, 4);
  EXPECT_EQ(info.format, SF_FORMAT_WAV | SF_FORMAT_FLOAT);
  std::vector<float> frames(8);
  EXPECT_EQ(sf_readf_float(f, frames.data(), 4), 4);
  sf_close(f);
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 2; ++c) EXPECT_EQ(frames[2 * i + c], channels[c][i]) << i << " " << c;
}

TEST(WavWriter, UnequalChannelsOrAnUnwritablePathAreInputErrors) {
  const TempDir dir;
  EXPECT_THROW(WriteMultichannelWav(dir / "b.wav", {{0.1, 0.2}, {0.1}}, 16000), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "b.wav"));
  EXPECT_THROW(WriteMultichannelWav(dir / "no" / "c.wav", {{0.1}}, 16000), InputError);
}

}  // namespace
}  // namespace diffloc
