// The built-in grid (scenarios/scenario_grid.cpp): every scene is heard, every cell is its scene
// heard through its front end and named by the rule, and a bad grid file names its line.
#include "scenarios/scenario_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "tests/test_util.h"

namespace diffloc {
namespace {

TEST(ScenarioGrid, EverySceneIsHeardAndEveryCellIsNamedByTheRule) {
  const std::vector<GridCell>& grid = BuiltinGrid();
  ASSERT_GE(grid.size(), 20u);
  // The paper's case first, through each front end.
  EXPECT_EQ(grid[0].name, "static-clap-nlos");
  EXPECT_EQ(grid[1].name, "static-clap-nlos-srp");
  EXPECT_EQ(grid[2].name, "static-clap-nlos-onset");
  std::set<std::string> scenes, names;
  for (const GridCell& cell : grid) {
    scenes.insert(cell.scene);
    EXPECT_TRUE(names.insert(cell.name).second) << cell.name;
    EXPECT_EQ(cell.name, CellName(cell.scene, cell.frontend));
  }
  const std::vector<std::string> all = BuiltinSceneNames();
  EXPECT_EQ(std::vector<std::string>(scenes.begin(), scenes.end()), all);
  EXPECT_EQ(CellName("x", "geometric"), "x");
  EXPECT_EQ(CellName("x", "gcc-phat"), "x-gcc");
  EXPECT_THROW(CellName("x", "music"), InputError);
  // A scene heard only through audio front ends is no built-in scenario by itself.
  EXPECT_FALSE(IsBuiltinScenario("static-clap-nlos-furnished"));
  EXPECT_THROW(LoadBuiltinScenario("static-clap-nlos-furnished"), InputError);
}

TEST(ScenarioGrid, ACellIsItsSceneHeardThroughItsFrontEnd) {
  for (const GridCell& cell : BuiltinGrid()) {
    SCOPED_TRACE(cell.name);
    const Scenario s = LoadBuiltinScenario(cell.name);
    EXPECT_EQ(s.name, cell.name);
    EXPECT_EQ(s.frontend, cell.frontend);
    EXPECT_EQ(s.file.string(), "builtin:" + cell.name);
  }
  // Heard through another front end and back, a scenario is what it was.
  const Scenario srp = LoadBuiltinScenario("static-clap-nlos-srp");
  const Scenario geometric = LoadBuiltinScenario("static-clap-nlos");
  Scenario back = HearThrough(HearThrough(srp, "onset"), "geometric");
  back.name = geometric.name;
  back.description = geometric.description;
  EXPECT_EQ(ScenarioToYaml(back), ScenarioToYaml(geometric));
  EXPECT_NE(ScenarioToYaml(srp).find("srp:"), std::string::npos);
  EXPECT_EQ(ScenarioToYaml(geometric).find("srp:"), std::string::npos);
  EXPECT_THROW(HearThrough(geometric, "music"), InputError);
}

TEST(ScenarioGrid, ABadGridNamesItsLine) {
  const std::vector<std::string> scenes{"a", "b"};
  auto message = [&](const std::string& text) {
    return testing::InputErrorMessage([&] { ParseScenarioGrid(text, "g.yaml", scenes); });
  };
  const std::vector<GridCell> ok =
      ParseScenarioGrid("- b: [onset, geometric]\n- a: [srp-phat]\n", "g.yaml", scenes);
  ASSERT_EQ(ok.size(), 3u);
  EXPECT_EQ(ok[0].name, "b-onset");
  EXPECT_EQ(ok[1].name, "b");
  EXPECT_EQ(ok[2].name, "a-srp");
  EXPECT_NE(message("- a: [geometric]\n- c: [onset]\n").find("g.yaml:2: 'c' is not a built-in"),
            std::string::npos);
  EXPECT_NE(message("- a: [geometric, music]\n").find("g.yaml:1: a: 'music' is not a front end"),
            std::string::npos);
  EXPECT_NE(message("- a: [onset, onset]\n").find("listed twice"), std::string::npos);
  EXPECT_NE(message("- a: []\n").find("expected a list of front ends"), std::string::npos);
  EXPECT_NE(message("a: [onset]\n").find("expected a list"), std::string::npos);
  EXPECT_NE(message("- {a: [onset], b: [onset]}\n").find("g.yaml:1: expected one"),
            std::string::npos);
  EXPECT_NE(message("- a: [onset\n").find("not valid YAML"), std::string::npos);
}

}  // namespace
}  // namespace diffloc
