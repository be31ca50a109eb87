// `diffloc doa` on an array larger than the onset front end's default frame allows: the frame
// follows the array's aperture instead of failing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/odas_reader.h"
#include "core/text_file.h"
#include "sim/wav_source.h"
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
  EXPECT_NE(r.err.find("onset frames of 128 samples (asked 64)"), std::string::npos) << r.err;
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

// Issue 27's Deliver 5: a recording heard with the front-end settings of the scenario that made
// it (its `frontend:` section, non-default band, grid and PHAT-β) gives that simulation's
// observations byte for byte, from a file or from --set; the defaults then do not.
TEST(DoaCommand, TheScenariosFrontEndSettingsReproduceItsObservations) {
  const testing::TempDir dir;
  const std::string frontend =
      "frontend:\n  kind: srp-phat\n  srp:\n    min_frequency_hz: 300\n"
      "    max_frequency_hz: 4000\n    grid_level: 3\n    phat_beta: 0.8\n";
  testing::WriteText(dir / "scene.yaml",
                     testing::PaperRoomScene("band", 2, "1.5, 5.0, 1.2", frontend));
  testing::WriteText(dir / "frontend.yaml", frontend);
  const std::string out = (dir / "sim").string();
  ASSERT_EQ(RunDiffloc({"simulate", (dir / "scene.yaml").string(), "--out", out}).code, 0);
  const std::string simulated = testing::ReadText(out + "/observations.json");
  const auto heard = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"doa", "--audio", out + "/audio.wav", "--array", "cube"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = RunDiffloc(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out;
  };
  EXPECT_TRUE(heard({"--settings", (dir / "frontend.yaml").string()}) == simulated);
  EXPECT_TRUE(heard({"--set", "srp.min_frequency_hz=300", "--set", "srp.max_frequency_hz=4000",
                     "--set", "frontend.srp.grid_level=3", "--set", "srp.phat_beta=0.8"}) ==
              simulated);
  EXPECT_FALSE(heard({}) == simulated);
  EXPECT_FALSE(heard({"--settings", (dir / "frontend.yaml").string(), "--set",
                      "srp.max_frequency_hz=8000"}) == simulated);
}

TEST(DoaCommand, BadFrontEndSettingsNameTheFileLineAndKey) {
  const testing::TempDir dir;
  WriteMultichannelWav(dir / "rec.wav",
                       testing::TwoClapRecording(MicArray::Cube(0.3), Vec3::UnitX(), 16000), 16000);
  testing::WriteText(dir / "typo.yaml", "frontend:\n  kind: srp-phat\n  srp:\n    bnad: 3\n");
  testing::WriteText(dir / "room.yaml", "room:\n  builtin: paper\n");
  testing::WriteText(dir / "geo.yaml", "frontend: geometric\n");
  testing::WriteText(dir / "onset.yaml", "frontend:\n  kind: onset\n");
  testing::WriteText(dir / "array.yaml", "frontend:\n  array:\n    side_m: 0.3\n");
  const std::string rec = (dir / "rec.wav").string();
  const auto file = [&](const char* name) { return (dir / name).string(); };
  testing::ExpectExitTwoNaming(
      testing::BadInputCases{
          {{"--array", "cube", "--settings", file("typo.yaml")}, "typo.yaml:4: frontend.srp.bnad"},
          {{"--array", "cube", "--settings", file("room.yaml")}, "room.yaml:1: room"},
          {{"--array", "cube", "--settings", file("geo.yaml")}, "does not hear audio"},
          {{"--array", "cube", "--settings", file("onset.yaml"), "--frontend", "gcc-phat"},
           "frontend.kind: onset, but the command line asks for gcc-phat"},
          {{"--array", "cube", "--settings", file("array.yaml")}, "not with --array"},
          {{"--array", "cube", "--set", "srp.grid_level"}, "expected KEY=VALUE"},
          {{"--array", "cube", "--set", "srp.grid_level=99"}, "--set"},
          {{"--array", "cube", "--set", "srp=3", "--set", "srp.grid_level=3"}, "not a section"},
          {{"--array", "cube", "--settings", file("none.yaml")}, "none.yaml"}},
      {"doa", "--audio", rec});
  // The settings' own array is the array when the command line names none.
  const CliResult own = RunDiffloc({"doa", "--audio", rec, "--settings", file("array.yaml")});
  EXPECT_EQ(own.code, 0) << own.err;
}

// Issue 27's known answer: srp-phat heard hop by hop — a file in blocks, and raw f32 bytes of the
// same audio arriving as a growing file in pieces of one frame, one hop and one second — gives
// the simulation's observations byte for byte.
TEST(DoaCommand, AFileInBlocksAndARawStreamHearWhatTheSimulationHeard) {
  const testing::TempDir dir;
  testing::WriteText(dir / "scene.yaml",
                     testing::PaperRoomScene("stream", 3, "1.5, 5.0, 1.2", "frontend: srp-phat\n"));
  const std::string out = (dir / "sim").string();
  ASSERT_EQ(RunDiffloc({"simulate", (dir / "scene.yaml").string(), "--out", out}).code, 0);
  const std::string simulated = testing::ReadText(out + "/observations.json");
  const CliResult blocks = RunDiffloc({"doa", "--audio", out + "/audio.wav", "--array", "cube"});
  ASSERT_EQ(blocks.code, 0) << blocks.err;
  EXPECT_TRUE(blocks.out == simulated);
  EXPECT_NE(blocks.err.find("375 hops of 128 samples"), std::string::npos) << blocks.err;

  // The raw bytes, written while `doa --stream` follows the file.
  const SoundFile wav = ReadSoundFile(out + "/audio.wav");
  std::string raw(wav.interleaved.size() * sizeof(float), '\0');
  for (std::size_t i = 0; i < wav.interleaved.size(); ++i) {
    const float v = static_cast<float>(wav.interleaved[i]);
    std::memcpy(raw.data() + i * sizeof(float), &v, sizeof v);
  }
  const std::filesystem::path growing = dir / "growing.f32";
  testing::WriteText(growing, "");
  std::thread writer([&] {
    std::ofstream f(growing, std::ios::binary | std::ios::app);
    const std::size_t frame = 8 * sizeof(float);
    std::size_t at = 0;
    for (const std::size_t piece : {frame, 128 * frame, 16000 * frame, raw.size()}) {
      const std::size_t n = std::min(piece, raw.size() - at);
      f.write(raw.data() + at, static_cast<std::streamsize>(n));
      f.flush();
      at += n;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const CliResult stream = RunDiffloc({"doa", "--stream", "--audio", growing.string(), "--format",
                                       "f32", "--array", "cube", "--idle-s", "0.5"});
  writer.join();
  ASSERT_EQ(stream.code, 0) << stream.err;
  EXPECT_TRUE(stream.out == simulated);
  testing::ExpectExitTwoNaming(
      testing::BadInputCases{{{"--channels", "6"}, "--channels: 6 channels, but the array has 8"},
                             {{"--rate", "48000"}, "--rate 48000"},
                             {{"--onset"}, "needs the whole recording"},
                             {{"--out", (dir / "x.json").string()}, "not with --out"}},
      {"doa", "--stream", "--audio", growing.string(), "--array", "cube", "--idle-s", "0.1"});
}

}  // namespace
}  // namespace diffloc
