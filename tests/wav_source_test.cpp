#include "sim/wav_source.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "scenarios/simulation.h"
#include "test_util.h"

namespace diffloc {
namespace {

// A 16 kHz mono WAV: 0.1 s bursts of a 2 kHz tone every 0.5 s, silence between, 2 s long.
void WriteBursts(const std::filesystem::path& path) {
  SF_INFO info{};
  info.samplerate = 16000;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(path.string().c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr);
  std::vector<double> x(32000, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = i / 16000.0;
    if (std::fmod(t, 0.5) < 0.1) x[i] = 0.5 * std::sin(2 * std::numbers::pi * 2000 * t);
  }
  sf_writef_double(f, x.data(), static_cast<sf_count_t>(x.size()));
  sf_close(f);
}

TEST(WavSource, BandProfileAndActivityOfToneBursts) {
  testing::TempDir dir;
  WriteBursts(dir / "bursts.wav");
  const WavAnalysis a = AnalyzeWav(dir / "bursts.wav");
  EXPECT_EQ(a.sample_rate, 16000);
  EXPECT_NEAR(a.duration_s, 2.0, 1e-9);
  EXPECT_EQ(a.profile_db[5], 0.0);  // the 2 kHz band is the strongest
  EXPECT_LT(a.profile_db[3], -10.0);
  EXPECT_LT(a.profile_db[7], -100.0);  // 8 kHz: at Nyquist for 16 kHz sampling
  ASSERT_EQ(a.active.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.active[i].first, 0.5 * i, 0.01);
    EXPECT_NEAR(a.active[i].second - a.active[i].first, 0.1, 0.02);
  }
}

TEST(WavSource, ScenarioWithARecordingSimulates) {
  testing::TempDir dir;
  WriteBursts(dir / "bursts.wav");
  testing::WriteText(dir / "wav.yaml",
                     "name: wav\nduration_s: 4\nroom:\n  builtin: paper\nsource:\n  signal: wav\n"
                     "  wav: bursts.wav\n  level_db: 90\n  position: [3.5, 5.4, 1.2]\nrobot:\n"
                     "  position: [3.5, 1.4, 0.6]\n");
  const Scenario s = LoadScenario((dir / "wav.yaml").string());
  const SimulationResult r = Simulate(s, TrueMesh(s));
  int active = 0;
  for (const TruthSample& t : r.truth) active += t.active;
  EXPECT_NEAR(active * 0.008, 0.8, 0.1);  // 8 bursts of 0.1 s in 4 s (the file loops)
  // Without a level, or with a missing file: errors naming the key.
  testing::WriteText(dir / "nolevel.yaml",
                     "room:\n  builtin: paper\nsource:\n  signal: wav\n  wav: bursts.wav\n"
                     "  position: [3.5, 5.4, 1.2]\nrobot:\n  position: [3.5, 1.4, 0.6]\n");
  EXPECT_THROW(LoadScenario((dir / "nolevel.yaml").string()), InputError);
  testing::WriteText(
      dir / "missing.yaml",
      "room:\n  builtin: paper\nsource:\n  signal: wav\n  wav: none.wav\n  level_db: 90\n"
      "  position: [3.5, 5.4, 1.2]\nrobot:\n  position: [3.5, 1.4, 0.6]\n");
  try {
    LoadScenario((dir / "missing.yaml").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml:5: source.wav: no such file"),
              std::string::npos)
        << e.what();
  }
}

TEST(WavSource, BadFilesAreInputErrors) {
  testing::TempDir dir;
  testing::WriteText(dir / "garbage.wav", std::string(500, 'x'));
  EXPECT_THROW(AnalyzeWav(dir / "garbage.wav"), InputError);
  EXPECT_THROW(AnalyzeWav(dir / "none.wav"), InputError);
}

}  // namespace
}  // namespace diffloc
