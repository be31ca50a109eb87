// Simulating a scenario: the same seed gives the same bytes, a moving robot faces its direction
// of travel, and every output (ODAS JSON, poses, truth, eight-channel audio) parses back.
#include "scenarios/simulation.h"

#include <gtest/gtest.h>

#include <sndfile.h>
#include <cmath>
#include <fstream>
#include <numbers>

#include "core/error.h"
#include "core/odas_reader.h"
#include "scenarios/scenario.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

TEST(Simulation, SameSeedSameBytesOtherSeedOtherBytes) {
  Scenario s = testing::ShortBuiltin("static-clap-nlos", 5);
  const Mesh mesh = TrueMesh(s);
  const std::string a = WriteOdasSsl(Simulate(s, mesh).observed.hops, 4);
  const std::string b = WriteOdasSsl(Simulate(s, mesh).observed.hops, 4);
  s.seed = 77;
  const std::string c = WriteOdasSsl(Simulate(s, mesh).observed.hops, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Simulation, AMovingRobotFacesItsDirectionOfTravel) {
  Scenario s = ParseScenario(
      "room:\n  builtin: paper\nduration_s: 4\nsource:\n  position: [1.0, 5.4, 1.2]\nrobot:\n"
      "  waypoints: [[1.0, 1.0, 0.6], [1.0, 2.0, 0.6]]\n  speed_mps: 0.5\n",
      "moving-robot.yaml", ".");
  const Pose start = RobotPoseAt(s, 0.0).pose, mid = RobotPoseAt(s, 1.0).pose,
             end = RobotPoseAt(s, 3.0).pose;
  EXPECT_TRUE(mid.position.isApprox(Vec3(1.0, 1.5, 0.6)));
  EXPECT_TRUE(end.position.isApprox(Vec3(1.0, 2.0, 0.6)));
  // Walking along +y: the array's x axis points along +y.
  EXPECT_TRUE((start.orientation * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  const SimulationResult r = Simulate(s, TrueMesh(s));
  ASSERT_GE(r.poses.size(), 40u);
  EXPECT_TRUE(r.poses[10].pose.position.isApprox(Vec3(1.0, 1.5, 0.6), 1e-9));
  // The source is straight ahead along x = 1, past the box: in sight all the time.
  for (const TruthSample& t : r.truth) ASSERT_TRUE(t.los) << t.t;
}

TEST(Simulation, WritesAllOutputsThatParseBack) {
  testing::TempDir dir;
  Scenario s = testing::ShortBuiltin("static-clap-nlos", 3);
  const SimulationResult r = Simulate(s, TrueMesh(s));
  WriteSimulation(r, s, LocalizerMesh(s), dir.path());
  for (const char* f :
       {"observations.json", "poses.txt", "truth.csv", "localizer_mesh.ply", "scenario.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const Scenario again = LoadScenario((dir / "scenario.yaml").string());
  EXPECT_EQ(ScenarioToYaml(again), ScenarioToYaml(s));
  const std::string truth = testing::ReadText(dir / "truth.csv");
  EXPECT_EQ(truth.rfind("t,x,y,z,active,los,source\n", 0), 0u);
  EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), static_cast<long>(r.truth.size()) + 1);
}

TEST(Simulation, SignalLevelWritesEightChannelAudioAndSrpFindsThePaths) {
  testing::TempDir dir;
  Scenario s = testing::ShortBuiltin("static-clap-nlos-srp", 3);
  const Mesh mesh = TrueMesh(s);
  const SimulationResult r = Simulate(s, mesh);
  ASSERT_EQ(r.recording.audio.size(), 8u);
  EXPECT_EQ(r.recording.audio[0].size(), 48000u);
  EXPECT_GT(r.recording.snr_db, 30);
  EXPECT_GT(r.recording.room.t60_s[5], 1.0);  // concrete and plaster: a live room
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
  EXPECT_NEAR(first[i * 8 + 3], r.recording.audio[3][i],
              1e-6 * std::abs(r.recording.audio[3][i]) + 1e-9);

  // The observations read back; before the first clap only noise: nothing at E >= 0.3.
  OdasReadOptions read;
  const auto hops = ReadOdasSsl(dir / "observations.json", read);
  EXPECT_EQ(hops.size(), r.observed.hops.size());
  const PathFinder finder(mesh, s.MakePathOptions());
  const auto paths = finder.Find(s.sources.front().track.At(0), s.robot.track.At(0));
  int reported = 0, on_a_path = 0;
  for (std::size_t h = 0; h < r.observed.hops.size(); ++h) {
    for (const ObservedDirection& d : r.observed.hops[h].sources) {
      if (d.energy < read.energy_threshold) continue;
      ASSERT_GE(r.truth[h].t, 0.4) << "a noise peak above the threshold";
      ++reported;
      double best = -1;
      for (const PropagationPath& p : paths) best = std::max(best, p.arrival_dir.dot(d.direction));
      on_a_path += best > std::cos(10 * std::numbers::pi / 180);
    }
  }
  EXPECT_GE(reported, 6);  // several hops per clap
  EXPECT_GE(on_a_path, 0.9 * reported);
  // Deterministic for the seed.
  EXPECT_EQ(SynthesizeRecording(s, mesh).audio, r.recording.audio);
}

// Several sources (issue 28): one truth row per source per hop, and the geometric front end
// reports both sources' direct paths.
TEST(Simulation, TwoSourcesGiveTruthRowsForEachAndTheFrontEndHearsBoth) {
  const char* yaml =
      "room:\n  size: [6, 5, 3]\nduration_s: 6\nlocalizer_mesh:\n  reconstructed: false\n"
      "sources:\n  - signal: speech_male\n    position: [1.5, 3.5, 1.5]\n"
      "  - signal: speech_female\n    position: [4.5, 3.5, 1.2]\n"
      "robot:\n  position: [3.0, 1.0, 1.0]\n";
  const Scenario s = ParseScenario(yaml, "two.yaml", ".");
  ASSERT_EQ(s.sources.size(), 2u);
  const SimulationResult r = Simulate(s, TrueMesh(s));
  ASSERT_EQ(r.truth.size(), 2 * r.observed.hops.size());
  EXPECT_EQ(TruthSourceCount(r.truth), 2);
  int both = 0;
  std::vector<int> heard(2, 0);
  for (std::size_t h = 0; h < r.observed.hops.size(); ++h) {
    const TruthSample& a = r.truth[2 * h];
    const TruthSample& b = r.truth[2 * h + 1];
    ASSERT_EQ(a.source_id, 0);
    ASSERT_EQ(b.source_id, 1);
    ASSERT_EQ(a.t, b.t);
    ASSERT_TRUE(a.source.isApprox(Vec3(1.5, 3.5, 1.5)));
    ASSERT_TRUE(b.source.isApprox(Vec3(4.5, 3.5, 1.2)));
    if (!a.active || !b.active) continue;
    ++both;
    for (int k = 0; k < 2; ++k) {
      const Vec3 direct = (r.truth[2 * h + k].source - Vec3(3.0, 1.0, 1.0)).normalized();
      for (const ObservedDirection& d : r.observed.hops[h].sources)
        if (d.direction.dot(direct) > std::cos(10 * std::numbers::pi / 180)) {
          ++heard[k];
          break;
        }
    }
  }
  ASSERT_GT(both, 50);
  // Each source's direct path is among the hop's directions in most hops where both talk.
  EXPECT_GT(heard[0], both / 2);
  EXPECT_GT(heard[1], both / 2);
  // truth.csv keeps them apart and reads back.
  testing::TempDir dir;
  WriteSimulation(r, s, LocalizerMesh(s), dir.path());
  const std::vector<TruthSample> back = ReadTruthCsv(dir / "truth.csv");
  ASSERT_EQ(back.size(), r.truth.size());
  EXPECT_EQ(back[3].source_id, 1);
  EXPECT_EQ(TruthOfSource(back, 1).size(), r.observed.hops.size());
  // The resolved scenario lists both and reads back to itself.
  const std::string resolved = ScenarioToYaml(s);
  EXPECT_NE(resolved.find("sources:"), std::string::npos);
  EXPECT_EQ(ScenarioToYaml(ParseScenario(resolved, "again.yaml", ".")), resolved);
}

// The array hears the sum: adding a second source leaves the first's share untouched (its draws
// are a lone source's), and what it adds starts at each microphone at the second source's
// direct-path delay — the time difference between two microphones is the image-free TDOA.
TEST(Simulation, ASecondSourceAddsItsOwnSoundWithItsDirectPathDelays) {
  const std::string room =
      "room:\n  size: [6, 5, 3]\nduration_s: 2\nlocalizer_mesh:\n  reconstructed: false\n"
      "frontend: srp-phat\nrobot:\n  position: [3.0, 1.0, 1.0]\n";
  const std::string a = "  - signal: clap\n    position: [1.5, 3.5, 1.5]\n";
  const Vec3 b_position(5.2, 1.3, 1.2);
  const std::string b = "  - signal: clap\n    position: [5.2, 1.3, 1.2]\n";
  const Scenario one = ParseScenario(room + "sources:\n" + a, "one.yaml", ".");
  const Scenario two = ParseScenario(room + "sources:\n" + a + b, "two.yaml", ".");
  const Mesh mesh = TrueMesh(one);
  const ArrayRecording r1 = SynthesizeRecording(one, mesh), r2 = SynthesizeRecording(two, mesh);
  ASSERT_EQ(r1.audio.size(), r2.audio.size());
  const double fs = r2.sample_rate_hz, c = two.SpeedOfSound();
  const std::vector<Vec3>& mics = two.signal.array.positions;
  // B's share per microphone, and where it first reaches a tenth of its peak.
  std::vector<double> first(mics.size());
  for (std::size_t m = 0; m < mics.size(); ++m) {
    std::vector<double> share(r2.audio[m].size());
    double peak = 0;
    for (std::size_t i = 0; i < share.size(); ++i) {
      share[i] = r2.audio[m][i] - r1.audio[m][i];
      peak = std::max(peak, std::abs(share[i]));
    }
    ASSERT_GT(peak, 1e-3) << "the second source is silent at microphone " << m;
    std::size_t i = 0;
    while (std::abs(share[i]) < 0.1 * peak) ++i;
    first[m] = static_cast<double>(i);
  }
  // The pair along which B's delays differ most.
  std::size_t p = 0, q = 1;
  double spread = 0;
  for (std::size_t m = 0; m < mics.size(); ++m)
    for (std::size_t n = 0; n < mics.size(); ++n) {
      const double d = ((b_position - (Vec3(3.0, 1.0, 1.0) + mics[m])).norm() -
                        (b_position - (Vec3(3.0, 1.0, 1.0) + mics[n])).norm());
      if (d > spread) spread = d, p = m, q = n;
    }
  EXPECT_NEAR(first[p] - first[q], spread / c * fs, 2.0);
}

// truth.csv: an older file without the source column reads as source 0; a source id out of
// range or rows out of order are refused with their line.
TEST(Simulation, TruthCsvReadsOldFilesAndRefusesBadSourceRows) {
  testing::TempDir dir;
  const auto write = [&](const std::string& text) {
    const std::filesystem::path f = dir / "truth.csv";
    std::ofstream(f) << text;
    return f;
  };
  const auto old = ReadTruthCsv(write("t,x,y,z,active,los\n0.1,1,2,3,1,0\n0.2,1,2,3,0,0\n"));
  ASSERT_EQ(old.size(), 2u);
  EXPECT_EQ(old[1].source_id, 0);
  const auto error = [&](const std::string& text) {
    return testing::InputErrorMessage([&] { ReadTruthCsv(write(text)); });
  };
  const std::string header = "t,x,y,z,active,los,source\n";
  EXPECT_NE(error(header + "0.1,1,2,3,1,0,4\n").find(":2: source: must be a whole number"),
            std::string::npos);
  EXPECT_NE(error(header + "0.1,1,2,3,1,0,0.5\n").find("source"), std::string::npos);
  EXPECT_NE(error(header + "0.1,1,2,3,1,0,1\n0.1,1,2,3,1,0,0\n").find(":3: source must increase"),
            std::string::npos);
  EXPECT_NE(error(header + "0.2,1,2,3,1,0,0\n0.1,1,2,3,1,0,1\n").find(":3: t must not decrease"),
            std::string::npos);
}

}  // namespace
}  // namespace diffloc
