// Reading an array's recording (sim/array_recording.cpp): resampling keeps a tone's frequency and
// level, and the file's problems are input errors naming it.
#include "sim/array_recording.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "sim/wav_writer.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

using testing::TempDir;

Channels Tone(int channels, double fs, double f, double seconds) {
  Channels c(channels, std::vector<double>(static_cast<std::size_t>(fs * seconds)));
  for (int m = 0; m < channels; ++m)
    for (std::size_t i = 0; i < c[m].size(); ++i)
      c[m][i] = 0.5 * std::sin(2 * std::numbers::pi * f * i / fs + m);
  return c;
}

TEST(ArrayRecording, A48kHzToneIsResampledTo16kHz) {
  const TempDir dir;
  const Channels tone = Tone(2, 48000, 1000, 0.5);
  WriteMultichannelWav(dir / "a.wav", tone, 48000);
  const RecordedChannels r = ReadArrayRecording(dir / "a.wav", 2);
  EXPECT_EQ(r.original_rate_hz, 48000);
  EXPECT_EQ(r.sample_rate_hz, 16000);
  ASSERT_EQ(r.channels.size(), 2u);
  ASSERT_EQ(r.channels[0].size(), 8000u);
  // Away from the ends, every third input sample is an output sample.
  double worst = 0;
  for (std::size_t i = 1000; i < 7000; ++i)
    worst = std::max(worst, std::abs(r.channels[1][i] - tone[1][3 * i]));
  EXPECT_LT(worst, 1e-3);
}

TEST(ArrayRecording, WrongChannelsSilenceOrNoFileAreInputErrorsNamingTheFile) {
  const TempDir dir;
  WriteMultichannelWav(dir / "two.wav", Tone(2, 16000, 500, 0.2), 16000);
  WriteMultichannelWav(dir / "quiet.wav", Channels(2, std::vector<double>(3200, 0.0)), 16000);
  for (const auto& [file, what] : std::vector<std::pair<std::string, std::string>>{
           {"two.wav", "channel"}, {"quiet.wav", "silen"}, {"none.wav", "none.wav"}}) {
    try {
      ReadArrayRecording(dir / file, file == "two.wav" ? 8 : 2);
      ADD_FAILURE() << file << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

// A recording in memory gets the file's checks and the file's resampling, its name in the messages.
TEST(ArrayRecording, InMemoryRecordingIsCheckedAndResampledAsAFileIs) {
  const TempDir dir;
  const Channels tone = Tone(2, 48000, 1000, 0.5);
  WriteMultichannelWav(dir / "a.wav", tone, 48000);
  const RecordedChannels from_file = ReadArrayRecording(dir / "a.wav", 2);
  // The file holds 32-bit floats: compare against what it holds.
  Channels held = tone;
  for (std::vector<double>& c : held)
    for (double& v : c) v = static_cast<float>(v);
  const RecordedChannels in_memory = PrepareArrayRecording(held, 48000, 2, "audio");
  EXPECT_EQ(in_memory.channels, from_file.channels);
  EXPECT_EQ(in_memory.original_rate_hz, 48000);

  const auto message = [](Channels channels, double rate, int expected) {
    return testing::InputErrorMessage(
        [&] { PrepareArrayRecording(std::move(channels), rate, expected, "audio"); });
  };
  EXPECT_EQ(message(Tone(2, 16000, 500, 0.1), 16000, 8),
            "audio: 2 channels, but the array has 8 microphones");
  EXPECT_EQ(message(Tone(2, 16000, 500, 0.1), 16000.5, 2),
            "audio: sample rate 16000.5 Hz is not a whole number of hertz");
  EXPECT_EQ(message(Tone(2, 4000, 500, 0.1), 4000, 2),
            "audio: sample rate 4000 Hz is outside [8000, 384000]");
  Channels ragged = Tone(2, 16000, 500, 0.1);
  ragged[1].pop_back();
  EXPECT_EQ(message(ragged, 16000, 2), "audio: channel 1 has 1599 samples, channel 0 1600");
  Channels bad = Tone(2, 16000, 500, 0.1);
  bad[1][7] = std::nan("");
  EXPECT_EQ(message(bad, 16000, 2), "audio: non-finite sample at frame 7");
  EXPECT_EQ(message(Channels(2, std::vector<double>(100, 0.0)), 16000, 2),
            "audio: the recording is silent (every sample is zero)");
}

}  // namespace
}  // namespace diffloc
