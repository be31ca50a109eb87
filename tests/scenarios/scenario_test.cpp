// Scenarios: every built-in parses, validates and round-trips, the paper's are placed as the
// design says, and bad scenarios name file, line and key.
#include "scenarios/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "core/propagation_paths.h"
#include "scenarios/scenario_grid.h"
#include "scenarios/simulation.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

TEST(Scenarios, EveryBuiltInParsesValidatesAndRoundTrips) {
  const auto names = BuiltinScenarioNames();
  ASSERT_GE(names.size(), 6u);
  for (const char* paper : {"static-clap-nlos", "static-speech-nlos", "moving-clap"})
    EXPECT_NE(std::find(names.begin(), names.end(), paper), names.end()) << paper;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(name);
    EXPECT_EQ(s.name, name);
    EXPECT_NO_THROW(ValidateScenarioGeometry(s, TrueMesh(s)));
    const std::string yaml = ScenarioToYaml(s);
    const Scenario again = ParseScenario(yaml, "resolved.yaml", ".");
    EXPECT_EQ(ScenarioToYaml(again), yaml);
  }
}

TEST(Scenarios, PaperScenariosArePlacedAsTheDesignSays) {
  const Scenario s = LoadScenario("static-clap-nlos");
  EXPECT_TRUE(s.sources.front().track.At(0).isApprox(Vec3(3.5, 5.4, 1.2)));
  EXPECT_TRUE(s.robot.track.At(0).isApprox(Vec3(3.5, 1.4, 0.6)));
  EXPECT_EQ(s.duration_s, 30);
  EXPECT_TRUE(s.localizer_mesh.reconstructed);
  ASSERT_TRUE(s.room);
  ASSERT_EQ(s.room->obstacles.size(), 1u);
  EXPECT_TRUE(s.room->obstacles[0].size.isApprox(Vec3(1.6, 0.8, 2.0)));
  const Scenario speech = LoadScenario("static-speech-nlos");
  EXPECT_EQ(speech.sources.front().signal, "speech_male");
  const Scenario moving = LoadScenario("moving-clap");
  EXPECT_NEAR(moving.sources.front().track.Duration(), 69.0, 3.0);
  EXPECT_NEAR(moving.sources.front().track.speed_mps, 0.3, 0.05);
}

// The off-plane onset scenes keep the paper scene's occlusion (no direct and no single-edge path:
// the box's depth blocks a leg of each) but break its symmetry: the first sound is one path,
// around the box's x = 2.7 side, 0.9 ms (31 cm) ahead of the next (on the plane the two arrive
// together and one short frame merges them: docs/decisions/2026-12-25-on-plane-clap.md).
TEST(Scenarios, OffPlaneOnsetScenesHaveOneFirstArrivalAroundAnEdge) {
  for (const char* name :
       {"static-clap-nlos-offplane-onset", "static-clap-nlos-offplane-furnished-onset"}) {
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(name);
    EXPECT_TRUE(s.sources.front().track.At(0).isApprox(Vec3(3.1, 5.4, 1.2)));
    EXPECT_TRUE(s.robot.track.At(0).isApprox(Vec3(3.5, 1.4, 0.6)));
    EXPECT_EQ(s.frontend, "onset");
    const PathFinder finder(TrueMesh(s), s.MakePathOptions());
    std::vector<PropagationPath> paths =
        finder.Find(s.sources.front().track.At(0), s.robot.track.At(0));
    ASSERT_GE(paths.size(), 2u);
    for (const PropagationPath& p : paths) {
      EXPECT_NE(p.kind, "direct");
      EXPECT_FALSE(p.diffractions == 1 && p.reflections == 0) << "single-edge path found";
    }
    std::sort(paths.begin(), paths.end(),
              [](const auto& a, const auto& b) { return a.delay_s < b.delay_s; });
    const PropagationPath& first = paths[0];
    EXPECT_EQ(first.kind, "diffraction");
    ASSERT_EQ(first.diffractions, 2);
    EXPECT_NEAR(first.points[1].x(), 2.7, 1e-6);
    EXPECT_NEAR(first.points[2].x(), 2.7, 1e-6);
    EXPECT_GT(paths[1].delay_s - first.delay_s, 0.9e-3);
  }
}

TEST(Scenarios, MovingClapIsOutOfSightForAboutTwentySeconds) {
  const Scenario s = LoadScenario("moving-clap");
  const SimulationResult r = Simulate(s, TrueMesh(s));
  double nlos_s = 0, first_nlos = -1;
  for (const TruthSample& t : r.truth)
    if (!t.los) {
      nlos_s += s.frontend_common.hop_s;
      if (first_nlos < 0) first_nlos = t.t;
    }
  EXPECT_GT(nlos_s, 17.0);
  EXPECT_LT(nlos_s, 26.0);
  EXPECT_TRUE(r.truth.front().los);  // starts in view
  EXPECT_TRUE(r.truth.back().los);   // and ends in view
  EXPECT_GT(first_nlos, 10.0);
}

// Each bad scenario must name the origin, the line and the key.
void ExpectBadScenario(const std::string& yaml, const std::string& where, const std::string& what) {
  try {
    const Scenario s = ParseScenario(yaml, "bad.yaml", ".");
    ValidateScenarioGeometry(s, TrueMesh(s));
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(where), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

const char* kGood =
    "name: t\nroom:\n  builtin: paper\nsource:\n  position: [3.5, 5.4, 1.2]\nrobot:\n"
    "  position: [3.5, 1.4, 0.6]\n";

TEST(Scenarios, GoodMinimalScenarioParses) {
  const Scenario s = ParseScenario(kGood, "good.yaml", ".");
  EXPECT_EQ(s.sources.front().signal, "clap");
  EXPECT_EQ(s.simulation.max_order, 3);
}

TEST(Scenarios, BadScenariosNameFileLineAndKey) {
  const std::string good = kGood;
  ExpectBadScenario(good + "colour: red\n", "bad.yaml:8: colour", "unknown key");
  ExpectBadScenario(good + "simulation:\n  max_ordr: 2\n", "bad.yaml:9: simulation.max_ordr",
                    "unknown key");
  ExpectBadScenario(good + "simulation:\n  max_order: -1\n", "bad.yaml:9: simulation.max_order",
                    "[0, 6]");
  ExpectBadScenario(good + "duration_s: .nan\n", "bad.yaml:8: duration_s", "not a finite number");
  ExpectBadScenario(good + "duration_s: abc\n", "bad.yaml:8: duration_s", "not a number");
  ExpectBadScenario(
      "room:\n  builtin: paper\nsource:\n  position: [3.5, 3.5, 1.0]\nrobot:\n  position: [3.5, "
      "1.4, 0.6]\n",
      "source.position", "not in the room's air");  // inside the obstacle
  ExpectBadScenario(
      "room:\n  builtin: paper\nsource:\n  position: [9, 5.4, 1.2]\nrobot:\n  position: [3.5, 1.4, "
      "0.6]\n",
      "source.position", "not in the room's air");  // outside the room
  ExpectBadScenario(
      "room:\n  builtin: paper\nsource:\n  waypoints: [[1, 1, 1], [2, 2, 1]]\n  speed_mps: -0.3\n"
      "robot:\n  position: [3.5, 1.4, 0.6]\n",
      "bad.yaml:5: source.speed_mps", "must be positive");
  ExpectBadScenario(
      "mesh:\n  file: /nonexistent/room.ply\nsource:\n  position: [1, 1, 1]\nrobot:\n  position: "
      "[2, 2, 1]\n",
      "bad.yaml:2: mesh.file", "no such file");
  ExpectBadScenario(
      "room:\n  builtin: castle\nsource:\n  position: [1, 1, 1]\nrobot:\n  position: [2, 2, 1]\n",
      "bad.yaml:2: room.builtin", "not one of");
  ExpectBadScenario(
      "room:\n  size: [7, 7, 3]\n  obstacles:\n    - {center: [3, 3], size: [1, 1, 9]}\n"
      "source:\n  position: [1, 1, 1]\nrobot:\n  position: [2, 2, 1]\n",
      "room", "lower than the ceiling");
  ExpectBadScenario(good + "source:\n  position: [1, 1, 1]\n", "bad.yaml:8: source",
                    "duplicate key");
  ExpectBadScenario("room: [1, 2\n", "bad.yaml:", "not valid YAML");
  ExpectBadScenario("", "bad.yaml", "empty scenario");
  ExpectBadScenario(good + "frontend:\n  spurious_rate: 2\n", "frontend", "spurious_rate");
  ExpectBadScenario(
      "room:\n  builtin: paper\nsource:\n  signal: whistle\n  position: [3.5, 5.4, 1.2]\nrobot:\n"
      "  position: [3.5, 1.4, 0.6]\n",
      "bad.yaml:4: source.signal", "'whistle' is not one of clap, speech_male, speech_female");
}

TEST(Scenarios, MissingFileOrUnknownNameIsAnInputError) {
  EXPECT_THROW(LoadScenario("/nonexistent/scenario.yaml"), InputError);
  EXPECT_THROW(LoadScenario("no-such-builtin"), InputError);
}

}  // namespace
}  // namespace diffloc
