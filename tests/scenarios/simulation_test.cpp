// Simulating a scenario: the same seed gives the same bytes, a moving robot faces its direction
// of travel, and every output (ODAS JSON, poses, truth, eight-channel audio) parses back.
#include "scenarios/simulation.h"

#include <gtest/gtest.h>

#include <sndfile.h>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/odas_reader.h"
#include "scenarios/scenario.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

TEST(Simulation, SameSeedSameBytesOtherSeedOtherBytes) {
  Scenario s = LoadScenario("static-clap-nlos");
  s.duration_s = 5;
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
  Scenario s = LoadScenario("static-clap-nlos");
  s.duration_s = 3;
  const SimulationResult r = Simulate(s, TrueMesh(s));
  WriteSimulation(r, s, LocalizerMesh(s), dir.path());
  for (const char* f :
       {"observations.json", "poses.txt", "truth.csv", "localizer_mesh.ply", "scenario.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const Scenario again = LoadScenario((dir / "scenario.yaml").string());
  EXPECT_EQ(ScenarioToYaml(again), ScenarioToYaml(s));
  const std::string truth = testing::ReadText(dir / "truth.csv");
  EXPECT_EQ(truth.rfind("t,x,y,z,active,los\n", 0), 0u);
  EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), static_cast<long>(r.truth.size()) + 1);
}

TEST(Simulation, SignalLevelWritesEightChannelAudioAndSrpFindsThePaths) {
  testing::TempDir dir;
  Scenario s = LoadScenario("static-clap-nlos-srp");
  s.duration_s = 3;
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
  const auto paths = finder.Find(s.source.track.At(0), s.robot.track.At(0));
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

}  // namespace
}  // namespace diffloc
