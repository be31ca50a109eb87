// The key tables (scenarios/scenario_keys.cpp): each key once per table and written as YAML
// reads it, and a table reads and writes its struct's members directly.
#include "scenarios/scenario_keys.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace diffloc {
namespace {

template <class T>
void ExpectDistinctKeys(const KeyTable<T>& table, const char* name) {
  std::set<std::string> keys;
  EXPECT_FALSE(table.empty()) << name;
  for (const KeyField<T>& f : table) {
    EXPECT_TRUE(keys.insert(f.key).second) << name << ": " << f.key << " twice";
    for (const char c : std::string(f.key))
      EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                  (c >= 'A' && c <= 'Z'))
          << name << ": " << f.key;
  }
}

TEST(ScenarioKeys, EveryTableHasEachKeyOnce) {
  ExpectDistinctKeys(ActivityKeys(), "activity");
  ExpectDistinctKeys(ReconstructionKeys(), "reconstruction");
  ExpectDistinctKeys(SimulationKeys(), "simulation");
  ExpectDistinctKeys(SharedFrontEndKeys(), "frontend");
  ExpectDistinctKeys(GeometricFrontEndKeys(), "frontend (geometric)");
  ExpectDistinctKeys(AudioKeys(), "frontend.audio");
  ExpectDistinctKeys(SrpKeys(), "frontend.srp");
  ExpectDistinctKeys(OnsetKeys(), "frontend.onset");
  // The two front-end tables never share a key: a key names one struct's member.
  for (const auto& g : GeometricFrontEndKeys())
    for (const auto& s : SharedFrontEndKeys()) EXPECT_NE(std::string(g.key), s.key);
}

TEST(ScenarioKeys, ATableWritesWhatItReads) {
  YamlMap map(YAML::Load("hop_s: 0.016\nmax_directions: 2\n"), "k.yaml", "frontend");
  FrontEndCommon common;
  ReadKeys(map, SharedFrontEndKeys(), &common);
  map.Finish();  // both keys were the table's
  EXPECT_EQ(common.hop_s, 0.016);
  EXPECT_EQ(common.max_directions, 2);
  EXPECT_EQ(common.noise_level_db, FrontEndCommon{}.noise_level_db);  // absent: kept
  YAML::Emitter out;
  out << YAML::BeginMap;
  WriteKeys(out, SharedFrontEndKeys(), common);
  out << YAML::EndMap;
  const YAML::Node back = YAML::Load(out.c_str());
  EXPECT_EQ(back.size(), SharedFrontEndKeys().size());
  EXPECT_EQ(back["hop_s"].as<double>(), 0.016);
  EXPECT_EQ(back["max_directions"].as<int>(), 2);
}

// `diffloc keys` lists what the resolved scenario.yaml holds: each documented key with a meaning,
// found at its section in the resolved YAML of a default scenario (geometric, or an onset one for
// the audio kinds' keys), with the same default.
TEST(ScenarioKeys, EveryDocumentedKeyIsWhereTheResolvedYamlPutsItWithItsDefault) {
  Scenario geometric;
  Scenario onset;
  onset.frontend = "onset";
  const YAML::Node resolved[] = {YAML::Load(ScenarioToYaml(geometric)),
                                 YAML::Load(ScenarioToYaml(onset))};
  const std::vector<ScenarioKeyDoc> docs = ScenarioKeyDocs();
  EXPECT_GT(docs.size(), 60u);
  for (const ScenarioKeyDoc& d : docs) {
    SCOPED_TRACE(d.key);
    EXPECT_GT(std::string(d.meaning).size(), 5u);
    bool found = false;
    for (const YAML::Node& root : resolved) {
      YAML::Node node = YAML::Clone(root);
      std::string rest = d.key;
      for (std::size_t dot; node && (dot = rest.find('.')) != std::string::npos;
           rest = rest.substr(dot + 1))
        node = node[rest.substr(0, dot)];
      if (!node || !node[rest]) continue;
      found = true;
      if (d.value == "true" || d.value == "false") {
        EXPECT_EQ(node[rest].as<bool>(), d.value == "true");
      } else {
        EXPECT_EQ(node[rest].as<double>(), std::stod(d.value));
      }
    }
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace diffloc
