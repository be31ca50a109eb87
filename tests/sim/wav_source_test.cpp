#include "sim/wav_source.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "scenarios/simulation.h"
#include "sim/source_waveform.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

// A mono WAV: 0.1 s bursts of a 2 kHz tone (or of white noise) every 0.5 s, silence between,
// 2 s long.
void WriteBursts(const std::filesystem::path& path, int rate = 16000, bool noise = false) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(path.string().c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr);
  std::vector<double> x(2 * rate, 0.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> white(-0.5, 0.5);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = i / static_cast<double>(rate);
    if (std::fmod(t, 0.5) < 0.1)
      x[i] = noise ? white(rng) : 0.5 * std::sin(2 * std::numbers::pi * 2000 * t);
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

// The signal-level front end plays the recording itself: a 44.1 kHz file is resampled to 16 kHz
// (the tone stays at 2 kHz, the gaps stay silent) and calibrated to level_db while it sounds.
TEST(WavSource, RecordingIsResampledAndPlayedThroughTheArray) {
  testing::TempDir dir;
  WriteBursts(dir / "bursts44.wav", 44100);
  const MonoAudio audio = ReadMonoAudio(dir / "bursts44.wav");
  const std::vector<double> x = RecordingWaveform(audio, 4.0, 16000);
  ASSERT_EQ(x.size(), 64000u);
  int crossings = 0;  // over the first burst, away from its edges
  for (std::size_t i = 160; i < 1440; ++i) crossings += (x[i] < 0) != (x[i + 1] < 0);
  EXPECT_NEAR(crossings / 2.0 / (1280 / 16000.0), 2000.0, 30.0);
  double gap = 0;
  for (std::size_t i = 2400; i < 7600; ++i) gap = std::max(gap, std::abs(x[i]));
  EXPECT_LT(gap, 1e-3);                          // windowed-sinc ringing dies within a few ms
  EXPECT_NEAR(x[2000 + 32000], x[2000], 1e-12);  // looped

  // Noise bursts (a pure tone gives PHAT a single bin to work with) in a furnished room (in the
  // bare paper room, T60 = 4 s, each burst's reverberation drowns the next one's onset).
  WriteBursts(dir / "noise44.wav", 44100, true);
  testing::WriteText(
      dir / "wav.yaml",
      "name: wav\nduration_s: 4\nroom:\n  size: [7, 7, 3]\n  floor_material: carpet\n"
      "  wall_material: wood\n  ceiling_material: carpet\nsource:\n  signal: wav\n"
      "  wav: noise44.wav\n  level_db: 90\n  position: [3.5, 5.4, 1.2]\nrobot:\n"
      "  position: [3.5, 1.4, 0.6]\nfrontend: srp-phat\n");
  // In line of sight here: the strongest direction of a strong hop is the direct one.
  const Scenario s = LoadScenario((dir / "wav.yaml").string());
  const SimulationResult r = Simulate(s, TrueMesh(s));
  ASSERT_EQ(r.recording.audio.size(), 8u);
  EXPECT_GT(r.recording.snr_db, 20);
  const Vec3 direct = (Vec3(3.5, 5.4, 1.2) - Vec3(3.5, 1.4, 0.6)).normalized();
  int strong = 0, towards = 0;
  for (const OdasFrame& f : r.observed.hops) {
    if (f.sources.front().energy < 0.3) continue;
    ++strong;
    towards += f.sources.front().direction.dot(direct) > std::cos(5 * std::numbers::pi / 180);
  }
  EXPECT_GE(strong, 8);  // the bursts are heard: at least one strong hop per burst
  EXPECT_GE(towards, 0.9 * strong);
}

TEST(WavSource, BadFilesAreInputErrors) {
  testing::TempDir dir;
  testing::WriteText(dir / "garbage.wav", std::string(500, 'x'));
  EXPECT_THROW(AnalyzeWav(dir / "garbage.wav"), InputError);
  EXPECT_THROW(AnalyzeWav(dir / "none.wav"), InputError);
}

}  // namespace
}  // namespace diffloc
