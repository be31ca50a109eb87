// Scenario YAML in and out (scenarios/scenario_yaml.cpp, scenario_keys.h): every plain key read,
// written back and read again to the same value.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <variant>

#include "core/error.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_keys.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

// A value for every key of `table`, different from the default in `defaults` (× 1.1, + 1, or
// flipped) unless `overrides` names one (where the rule would make an invalid scenario). Written
// as the YAML lines of one map at `indent` spaces, numbers with 6 significant digits (the
// resolved YAML keeps 10).
template <class T>
std::string NonDefaultKeys(const KeyTable<T>& table, const T& defaults, int indent,
                           const std::map<std::string, std::string>& overrides = {}) {
  std::ostringstream yaml;
  for (const KeyField<T>& f : table) {
    yaml << std::string(indent, ' ') << f.key << ": ";
    if (overrides.count(f.key)) {
      yaml << overrides.at(f.key) << "\n";
      continue;
    }
    std::visit(
        [&](auto member) {
          const auto value = defaults.*member;
          using V = std::decay_t<decltype(value)>;
          char text[64];
          if constexpr (std::is_same_v<V, double>)
            std::snprintf(text, sizeof text, "%.6g", value == 0 ? 0.05 : 1.1 * value);
          if constexpr (std::is_same_v<V, int>) std::snprintf(text, sizeof text, "%d", value + 1);
          if constexpr (std::is_same_v<V, bool>)
            std::snprintf(text, sizeof text, "%s", value ? "false" : "true");
          yaml << text << "\n";
        },
        f.member);
  }
  return yaml.str();
}

// Every key of `table` has the same value in a and b, and differs from the default (so that a
// key the reader or the writer dropped shows).
template <class T>
void ExpectSameNonDefault(const KeyTable<T>& table, const T& a, const T& b, const T& defaults,
                          const std::string& where) {
  for (const KeyField<T>& f : table)
    std::visit(
        [&](auto member) {
          EXPECT_EQ(a.*member, b.*member) << where << "." << f.key << " changed on the way";
          EXPECT_NE(a.*member, defaults.*member) << where << "." << f.key << " kept its default";
        },
        f.member);
}

const char* kBase = "room:\n  builtin: paper\nduration_s: 2\nrobot:\n  position: [3.5, 1.4, 0.6]\n";

TEST(ScenarioYaml, EveryGeometricKeySurvivesReadWriteRead) {
  const Scenario defaults;
  std::string yaml =
      std::string(kBase) + "source:\n  position: [3.5, 5.4, 1.2]\n  activity:\n" +
      NonDefaultKeys(ActivityKeys(), defaults.sources.front().activity, 4) +
      "localizer_mesh:\n  reconstructed: true\n" +
      NonDefaultKeys(ReconstructionKeys(), defaults.localizer_mesh.reconstruction, 2) +
      "simulation:\n" +
      NonDefaultKeys(SimulationKeys(), defaults.simulation, 2, {{"max_diffractions", "1"}}) +
      "frontend:\n  kind: geometric\n" +
      NonDefaultKeys(SharedFrontEndKeys(), defaults.frontend_common, 2) +
      NonDefaultKeys(GeometricFrontEndKeys(), defaults.geometric, 2);
  const Scenario a = ParseScenario(yaml, "every-key.yaml", ".");
  const Scenario b = ParseScenario(ScenarioToYaml(a), "resolved.yaml", ".");
  ExpectSameNonDefault(ActivityKeys(), a.sources.front().activity, b.sources.front().activity,
                       defaults.sources.front().activity, "source.activity");
  ExpectSameNonDefault(ReconstructionKeys(), a.localizer_mesh.reconstruction,
                       b.localizer_mesh.reconstruction, defaults.localizer_mesh.reconstruction,
                       "localizer_mesh");
  ExpectSameNonDefault(SimulationKeys(), a.simulation, b.simulation, defaults.simulation,
                       "simulation");
  ExpectSameNonDefault(SharedFrontEndKeys(), a.frontend_common, b.frontend_common,
                       defaults.frontend_common, "frontend");
  ExpectSameNonDefault(GeometricFrontEndKeys(), a.geometric, b.geometric, defaults.geometric,
                       "frontend");
  // The keys written by hand.
  EXPECT_EQ(b.name, "every-key");
  EXPECT_EQ(b.duration_s, 2);
  EXPECT_EQ(b.frontend, "geometric");
  EXPECT_TRUE(b.sources.front().track.At(0).isApprox(Vec3(3.5, 5.4, 1.2)));
  EXPECT_TRUE(b.robot.track.At(0).isApprox(Vec3(3.5, 1.4, 0.6)));
  ASSERT_TRUE(b.room);
  EXPECT_EQ(b.room->obstacles.size(), 1u);
  EXPECT_EQ(ScenarioToYaml(b), ScenarioToYaml(a));
}

TEST(ScenarioYaml, EverySignalLevelKeySurvivesReadWriteRead) {
  const Scenario defaults;
  // A hop of 512 samples at 32 kHz: the hop must be a whole number of samples.
  std::string yaml =
      std::string(kBase) + "source:\n  position: [3.5, 5.4, 1.2]\n  signal: speech_male\n" +
      "frontend:\n  kind: onset\n" +
      NonDefaultKeys(SharedFrontEndKeys(), defaults.frontend_common, 2, {{"hop_s", "0.016"}}) +
      "  array:\n    side_m: 0.25\n  audio:\n    snr_db: 40\n" +
      NonDefaultKeys(AudioKeys(), defaults.signal.audio, 4,
                     {{"sample_rate_hz", "32000"}, {"filter_taps", "2048"}}) +
      "  srp:\n" +
      NonDefaultKeys(SrpKeys(), defaults.signal.srp, 4,
                     {{"frame", "1024"}, {"grid_level", "3"}, {"phat_beta", "0.5"}}) +
      "  onset:\n" +
      NonDefaultKeys(OnsetKeys(), defaults.signal.onset, 4,
                     {{"frame", "128"}, {"step", "32"}, {"phat_beta", "0.7"}});
  const Scenario a = ParseScenario(yaml, "every-signal-key.yaml", ".");
  const Scenario b = ParseScenario(ScenarioToYaml(a), "resolved.yaml", ".");
  ExpectSameNonDefault(SharedFrontEndKeys(), a.frontend_common, b.frontend_common,
                       defaults.frontend_common, "frontend");
  ExpectSameNonDefault(AudioKeys(), a.signal.audio, b.signal.audio, defaults.signal.audio,
                       "frontend.audio");
  ExpectSameNonDefault(SrpKeys(), a.signal.srp, b.signal.srp, defaults.signal.srp, "frontend.srp");
  ExpectSameNonDefault(OnsetKeys(), a.signal.onset, b.signal.onset, defaults.signal.onset,
                       "frontend.onset");
  ASSERT_TRUE(b.signal.snr_db);
  EXPECT_EQ(*b.signal.snr_db, 40);
  EXPECT_EQ(b.sources.front().signal, "speech_male");
  EXPECT_EQ(b.frontend, "onset");
  ASSERT_EQ(b.signal.array.positions.size(), 8u);
  EXPECT_NEAR(b.signal.array.positions[0].norm(), 0.125 * std::sqrt(3.0), 1e-12);
  // The hop in samples follows the shared hop and the sample rate.
  EXPECT_EQ(b.signal.srp.hop, 512);
  EXPECT_EQ(ScenarioToYaml(b), ScenarioToYaml(a));
}

// A seven-line scenario: the paper room, a source behind the box and the robot before it.
const char* kPaperPair =
    "name: t\nroom:\n  builtin: paper\nsource:\n  position: [3.5, 5.4, 1.2]\nrobot:\n"
    "  position: [3.5, 1.4, 0.6]\n";

// The scenario must be refused with a message containing `where` and `what`.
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

// A key of one front-end kind given to the other is an error, named.
TEST(ScenarioYaml, AGeometricKeyOnTheSignalFrontEndIsAnError) {
  ExpectBad(std::string(kBase) +
                "source:\n  position: [3.5, 5.4, 1.2]\nfrontend:\n  kind: srp-phat\n"
                "  spread_fraction: 0.2\n",
            "frontend.spread_fraction", "only for the kinds that hear paths (geometric)");
}

// A struct's range check names the key as written and its value.
TEST(ScenarioYaml, ABadActivityNamesItsKeyAndValue) {
  ExpectBad(std::string(kBase) + "source:\n  position: [3.5, 5.4, 1.2]\n  activity:\n" +
                "    clap_burst_s: 2\n",
            "bad.yaml", "source.activity: clap_burst_s = 2: must be in (0, 1]");
}

// The room's checks name the element as the YAML writes it.
TEST(ScenarioYaml, OverlappingObstaclesAreNamedByIndex) {
  ExpectBad(
      "room:\n  size: [7, 7, 3]\n  obstacles:\n    - {center: [3, 3], size: [1, 1, 1]}\n"
      "    - {center: [3.5, 3], size: [1, 1, 1]}\nsource:\n  position: [1, 1, 1]\n"
      "robot:\n  position: [6, 6, 0.6]\n",
      "bad.yaml", "room: obstacles[1]: overlaps or touches obstacles[0]");
}

TEST(ScenarioYaml, FrontendSwitchAndItsKeys) {
  const std::string base = kPaperPair;
  EXPECT_EQ(ParseScenario(base + "frontend: srp-phat\n", "a.yaml", ".").frontend, "srp-phat");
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
            "frontend.spread_fraction", "only for the kinds that hear paths (geometric)");
  ExpectBad(base + "frontend:\n  array:\n    side_m: 0.3\n", "frontend.array",
            "only for the kinds that hear audio (srp-phat, onset");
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
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  srp:\n    phat_beta: 1.5\n", "frontend.srp",
            "phat_beta = 1.5");
  ExpectBad(base + "frontend:\n  kind: onset\n  onset:\n    phat_beta: -0.5\n",
            "frontend.onset", "phat_beta = -0.5");
  // The onset front end is a kind of its own; its old place says where it went.
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  srp:\n    onset: true\n",
            "frontend.srp.onset", "kind: onset");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  onset:\n    frame: 128\n", "frontend.onset",
            "only for kind: onset");
  ExpectBad(base + "frontend:\n  kind: music\n", "frontend.kind", "not one of geometric, srp-phat, onset");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  audio:\n    filter_taps: 7\n", "frontend.audio",
            "filter_taps = 7: must be even and in [16, 8192]");
  ExpectBad(base + "frontend:\n  kind: srp-phat\n  srp:\n    frames: 512\n", "frontend.srp.frames",
            "unknown key");
}

}  // namespace
}  // namespace diffloc

namespace diffloc {
namespace {

std::string WithSources(const std::string& sources) {
  return "room:\n  builtin: paper\nrobot:\n  position: [3.5, 1.4, 0.6]\n" + sources;
}

// sources: a list of one to kMaxSources, each checked as source: is, errors named by index.
TEST(ScenarioYaml, SourcesAreAListNamedByIndexInErrors) {
  const Scenario two = ParseScenario(
      WithSources("sources:\n  - signal: clap\n    position: [3.5, 5.4, 1.2]\n"
                  "  - signal: speech_female\n    position: [1.4, 2.4, 1.6]\n"),
      "two.yaml", ".");
  ASSERT_EQ(two.sources.size(), 2u);
  EXPECT_EQ(two.sources[1].signal, "speech_female");
  // One source written back as source:, as before.
  const Scenario one = ParseScenario(
      WithSources("sources:\n  - signal: clap\n    position: [3.5, 5.4, 1.2]\n"), "one.yaml", ".");
  EXPECT_NE(ScenarioToYaml(one).find("source:"), std::string::npos);
  EXPECT_EQ(ScenarioToYaml(one).find("sources:"), std::string::npos);

  const auto error = [](const std::string& text) {
    return testing::InputErrorMessage([&] { ParseScenario(WithSources(text), "bad.yaml", "."); });
  };
  EXPECT_NE(error("sources:\n  - signal: clap\n    position: [3.5, 5.4, 1.2]\n"
                  "  - signal: whistle\n    position: [1, 2, 1]\n")
                .find("sources[1].signal"),
            std::string::npos);
  EXPECT_NE(error("sources:\n  - signal: clap\n").find("sources[0]"), std::string::npos);
  EXPECT_NE(error("sources: []\n").find("give 1 to 4 sources"), std::string::npos);
  std::string five = "sources:\n";
  for (int k = 0; k < 5; ++k) five += "  - position: [" + std::to_string(1 + k) + ", 2, 1]\n";
  EXPECT_NE(error(five).find("found 5"), std::string::npos);
  EXPECT_NE(error("source:\n  position: [1, 2, 1]\nsources:\n  - position: [2, 2, 1]\n")
                .find("not both"),
            std::string::npos);
  EXPECT_NE(error("").find("a scenario needs a source"), std::string::npos);
}

// Every source must stand in the room's air; the message names which.
TEST(ScenarioYaml, ASecondSourceInsideTheBoxIsNamed) {
  const Scenario s = ParseScenario(
      WithSources("sources:\n  - position: [3.5, 5.4, 1.2]\n  - position: [3.5, 3.5, 1.0]\n"),
      "inside.yaml", ".");
  try {
    ValidateScenarioGeometry(s, TrueMesh(s));
    FAIL() << "a source inside the box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sources[1].position"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace diffloc
