// Scenario YAML in and out (scenarios/scenario_yaml.cpp, scenario_keys.h): every plain key read,
// written back and read again to the same value.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <variant>

#include "scenarios/scenario.h"
#include "scenarios/scenario_keys.h"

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
          if constexpr (std::is_same_v<V, bool>) std::snprintf(text, sizeof text, "%s", value ? "false" : "true");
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

const char* kBase =
    "room:\n  builtin: paper\nduration_s: 2\nrobot:\n  position: [3.5, 1.4, 0.6]\n";

TEST(ScenarioYaml, EveryGeometricKeySurvivesReadWriteRead) {
  const Scenario defaults;
  std::string yaml = std::string(kBase) + "source:\n  position: [3.5, 5.4, 1.2]\n  activity:\n" +
                     NonDefaultKeys(ActivityKeys(), defaults.source.activity, 4) +
                     "localizer_mesh:\n  reconstructed: true\n" +
                     NonDefaultKeys(ReconstructionKeys(), defaults.localizer_mesh.reconstruction, 2) +
                     "simulation:\n" +
                     NonDefaultKeys(SimulationKeys(), defaults.simulation, 2,
                                    {{"max_diffractions", "1"}}) +
                     "frontend:\n  kind: geometric\n" +
                     NonDefaultKeys(SharedFrontEndKeys(), defaults.frontend_common, 2) +
                     NonDefaultKeys(GeometricFrontEndKeys(), defaults.geometric, 2);
  const Scenario a = ParseScenario(yaml, "every-key.yaml", ".");
  const Scenario b = ParseScenario(ScenarioToYaml(a), "resolved.yaml", ".");
  ExpectSameNonDefault(ActivityKeys(), a.source.activity, b.source.activity,
                       defaults.source.activity, "source.activity");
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
  EXPECT_EQ(b.frontend, FrontEndKind::kGeometric);
  EXPECT_TRUE(b.source.track.At(0).isApprox(Vec3(3.5, 5.4, 1.2)));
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
      "frontend:\n  kind: srp-phat\n" +
      NonDefaultKeys(SharedFrontEndKeys(), defaults.frontend_common, 2, {{"hop_s", "0.016"}}) +
      "  array:\n    side_m: 0.25\n  audio:\n    snr_db: 40\n" +
      NonDefaultKeys(AudioKeys(), defaults.signal.audio, 4,
                     {{"sample_rate_hz", "32000"}, {"filter_taps", "2048"}}) +
      "  srp:\n" +
      NonDefaultKeys(SrpKeys(), defaults.signal.srp, 4,
                     {{"frame", "1024"}, {"grid_level", "3"}}) +
      "    onset:\n" +
      NonDefaultKeys(OnsetKeys(), defaults.signal.onset, 6, {{"frame", "128"}, {"step", "32"}});
  const Scenario a = ParseScenario(yaml, "every-signal-key.yaml", ".");
  const Scenario b = ParseScenario(ScenarioToYaml(a), "resolved.yaml", ".");
  ExpectSameNonDefault(SharedFrontEndKeys(), a.frontend_common, b.frontend_common,
                       defaults.frontend_common, "frontend");
  ExpectSameNonDefault(AudioKeys(), a.signal.audio, b.signal.audio, defaults.signal.audio,
                       "frontend.audio");
  ExpectSameNonDefault(SrpKeys(), a.signal.srp, b.signal.srp, defaults.signal.srp,
                       "frontend.srp");
  ExpectSameNonDefault(OnsetKeys(), a.signal.onset, b.signal.onset, defaults.signal.onset,
                       "frontend.srp.onset");
  EXPECT_TRUE(b.signal.onset.enabled);
  ASSERT_TRUE(b.signal.snr_db);
  EXPECT_EQ(*b.signal.snr_db, 40);
  EXPECT_EQ(b.source.signal, "speech_male");
  EXPECT_EQ(b.frontend, FrontEndKind::kSrpPhat);
  ASSERT_EQ(b.signal.array.positions.size(), 8u);
  EXPECT_NEAR(b.signal.array.positions[0].norm(), 0.125 * std::sqrt(3.0), 1e-12);
  // The hop in samples follows the shared hop and the sample rate.
  EXPECT_EQ(b.signal.srp.hop, 512);
  EXPECT_EQ(ScenarioToYaml(b), ScenarioToYaml(a));
}

// A key of one front-end kind given to the other is an error, named.
TEST(ScenarioYaml, AGeometricKeyOnTheSignalFrontEndIsAnError) {
  const std::string yaml = std::string(kBase) +
                           "source:\n  position: [3.5, 5.4, 1.2]\nfrontend:\n  kind: srp-phat\n"
                           "  spread_fraction: 0.2\n";
  try {
    ParseScenario(yaml, "mixed.yaml", ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frontend.spread_fraction"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only for kind: geometric"), std::string::npos) << e.what();
  }
}

// A struct's range check names the key as written and its value.
TEST(ScenarioYaml, ABadActivityNamesItsKeyAndValue) {
  const std::string yaml = std::string(kBase) +
                           "source:\n  position: [3.5, 5.4, 1.2]\n  activity:\n"
                           "    clap_burst_s: 2\n";
  try {
    ParseScenario(yaml, "burst.yaml", ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("source.activity: clap_burst_s = 2: must be in (0, 1]"),
              std::string::npos)
        << e.what();
  }
}

// The room's checks name the element as the YAML writes it.
TEST(ScenarioYaml, OverlappingObstaclesAreNamedByIndex) {
  const std::string yaml =
      "room:\n  size: [7, 7, 3]\n  obstacles:\n    - {center: [3, 3], size: [1, 1, 1]}\n"
      "    - {center: [3.5, 3], size: [1, 1, 1]}\nsource:\n  position: [1, 1, 1]\n"
      "robot:\n  position: [6, 6, 0.6]\n";
  try {
    ParseScenario(yaml, "overlap.yaml", ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("room: obstacles[1]: overlaps or touches obstacles[0]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace diffloc
