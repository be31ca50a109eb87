// The signal-level front end inside scenarios (issue 5): the `frontend` switch and its keys, the
// audio a simulation writes, and what SRP-PHAT reports in the paper room.
#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>

#include "core/error.h"
#include "core/odas_reader.h"
#include "scenarios/scenario.h"
#include "scenarios/simulation.h"
#include "sim/array_signal.h"
#include "test_util.h"

namespace diffloc {
namespace {

const char* kBase =
    "name: t\nroom:\n  builtin: paper\nsource:\n  position: [3.5, 5.4, 1.2]\nrobot:\n"
    "  position: [3.5, 1.4, 0.6]\n";

void ExpectBad(const std::string& yaml, const std::string& where, const std::string& what) {
  try {
    ParseScenario(yaml, "bad.yaml", ".");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(where), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(SignalScenario, FrontendSwitchAndItsKeys) {
  const std::string base = kBase;
  EXPECT_EQ(ParseScenario(base + "frontend: srp-phat\n", "a.yaml", ".").frontend, FrontEndKind::kSrpPhat);
  const Scenario s = ParseScenario(
      base +
          "frontend:\n  kind: srp-phat\n  array:\n    microphones: [[0, 0, 0], [0.2, 0, 0], "
          "[0, 0.2, 0], [0, 0, 0.2]]\n  audio:\n    snr_db: 20\n  srp:\n    grid_level: 3\n",
      "b.yaml", ".");
  EXPECT_EQ(s.signal.array.size(), 4);
  EXPECT_EQ(s.signal.srp.grid_level, 3);
  EXPECT_EQ(s.signal.srp.hop, 128);  // 8 ms at 16 kHz
  ASSERT_TRUE(s.signal.snr_db.has_value());
  EXPECT_EQ(*s.signal.snr_db, 20);
  EXPECT_EQ(ParseScenario(base, "c.yaml", ".").signal.array.size(), 8);  // the 0.3 m cube

  ExpectBad(base + "frontend: srp\n", "bad.yaml:8: frontend", "not one of geometric, srp-phat");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  spread_fraction: 0.2\n",
            "frontend.spread_fraction", "only for kind: geometric");
  ExpectBad(base + "frontend:\n  array:\n    side_m: 0.3\n", "frontend.array",
            "only for kind: srp-phat");
  ExpectBad(base +
                "frontend:\n  kind: srp-phat\n  array:\n    side_m: 0.3\n    microphones: "
                "[[0, 0, 0], [1, 0, 0]]\n",
            "frontend.array", "not both");
  ExpectBad(base +
                "frontend:\n  kind: srp-phat\n  array:\n    microphones: [[0, 0, 0], [0.001, "
                "0, 0]]\n",
            "frontend.array.microphones", "closer than 1 cm");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  hop_s: 0.0081\n", "frontend.hop_s",
            "whole number of samples");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  srp:\n    max_frequency_hz: 9000\n",
            "frontend.srp.max_frequency_hz", "half the sample rate");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  audio:\n    filter_taps: 7\n", "frontend.audio",
            "filter_taps = 7: must be even and in [16, 8192]");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  srp:\n    frames: 512\n", "frontend.srp.frames",
            "unknown key");
}

// Pure delays d1 then d2 (emission blocks switch at 0.1 s) on a sine: the crossfade never
// overshoots and never jumps.
TEST(SignalScenario, MovingResponsesCrossfadeWithoutClicks) {
  const double fs = 16000, f = 500;
  std::vector<double> x(8000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * 3.14159265358979 * f * i / fs);
  auto delay = [](int d) {
    auto ir = std::make_shared<ArrayImpulseResponse>();
    ir->mics.assign(1, std::vector<double>(d + 1, 0.0));
    ir->mics[0][d] = 1.0;
    return std::shared_ptr<const ArrayImpulseResponse>(ir);
  };
  const auto a = delay(10), b = delay(23);
  const Channels y = RenderArraySignals(x, fs, 1, 0.05, [&](double t) { return t < 0.1 ? a : b; });
  double jump = 0, peak = 0;
  for (std::size_t i = 100; i + 1 < x.size(); ++i) {
    jump = std::max(jump, std::abs(y[0][i + 1] - y[0][i]));
    peak = std::max(peak, std::abs(y[0][i]));
  }
  EXPECT_LE(peak, 1.0 + 1e-9);
  EXPECT_LE(jump, 2 * 3.14159265358979 * f / fs * 1.05);  // a sine's own largest step
  EXPECT_NEAR(y[0][200], x[190], 1e-9);                   // before: delay 10 exactly
  EXPECT_NEAR(y[0][4000], x[3977], 1e-9);                 // after: delay 23 exactly
}

TEST(SignalScenario, SimulationWritesEightChannelAudioAndSrpFindsThePaths) {
  testing::TempDir dir;
  Scenario s = LoadScenario("static-clap-nlos-srp");
  s.duration_s = 3;
  const Mesh mesh = TrueMesh(s);
  const SimulationResult r = Simulate(s, mesh);
  ASSERT_EQ(r.audio.size(), 8u);
  EXPECT_EQ(r.audio[0].size(), 48000u);
  EXPECT_GT(r.snr_db, 30);
  EXPECT_GT(r.room.t60_s[5], 1.0);  // concrete and plaster: a live room
  WriteSimulation(r, s, LocalizerMesh(s), dir.path());
  SF_INFO info{};
  SNDFILE* f = sf_open((dir / "audio.wav").string().c_str(), SFM_READ, &info);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(info.channels, 8);
  EXPECT_EQ(info.samplerate, 16000);
  EXPECT_EQ(info.frames, 48000);
  std::vector<float> first(8 * 48000);
  EXPECT_EQ(sf_readf_float(f, first.data(), 48000), 48000);
  sf_close(f);
  const std::size_t i = 8500;  // during the first clap's reverberation
  EXPECT_NEAR(first[i * 8 + 3], r.audio[3][i], 1e-6 * std::abs(r.audio[3][i]) + 1e-9);

  // The observations read back; before the first clap only noise: nothing at E >= 0.3.
  OdasReadOptions read;
  const auto hops = ReadOdasSsl(dir / "observations.json", read);
  EXPECT_EQ(hops.size(), r.frames.size());
  const PathFinder finder(mesh, s.MakePathOptions());
  const auto paths = finder.Find(s.source.track.At(0), s.robot.track.At(0));
  int reported = 0, on_a_path = 0;
  for (std::size_t h = 0; h < r.frames.size(); ++h) {
    for (const ObservedDirection& d : r.frames[h].sources) {
      if (d.energy < read.energy_threshold) continue;
      ASSERT_GE(r.truth[h].t, 0.4) << "a noise peak above the threshold";
      ++reported;
      double best = -1;
      for (const PropagationPath& p : paths) best = std::max(best, p.arrival_dir.dot(d.direction));
      on_a_path += best > std::cos(10 * 3.14159265358979 / 180);
    }
  }
  EXPECT_GE(reported, 6);  // several hops per clap
  EXPECT_GE(on_a_path, 0.9 * reported);
  // Deterministic for the seed.
  EXPECT_EQ(SynthesizeRecording(s, mesh).audio, r.audio);
}

}  // namespace
}  // namespace diffloc
