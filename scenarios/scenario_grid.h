// diffloc: the built-in scenarios as a grid — each built-in scene (scenarios/builtin/NAME.yaml,
// a scenario file that names no front end) heard through each front end the grid file gives it
// (scenarios/grid/suite.yaml). A cell is a scenario: its name is the scene's followed by the front
// end's suffix (FrontEndType::suffix: static-clap-nlos + srp-phat = static-clap-nlos-srp), and the
// suite runs the cells in the grid file's order.
#pragma once

#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace diffloc {

struct GridCell {
  std::string name;      // CellName(scene, frontend)
  std::string scene;     // a file stem of scenarios/builtin/
  std::string frontend;  // a FrontEndTypes() name
};

// "SCENE" + the front end's suffix. Throws InputError for a front end not in FrontEndTypes().
std::string CellName(const std::string& scene, const std::string& frontend);

// Reads a grid: a YAML list of one-key mappings `SCENE: [FRONT_END, …]`, cells in list order.
// Throws InputError "ORIGIN:LINE: …" for a malformed entry, a scene not in `scenes`, an unknown or
// repeated front end, or two cells of one name.
std::vector<GridCell> ParseScenarioGrid(const std::string& text, const std::string& origin,
                                        const std::vector<std::string>& scenes);

// The built-in grid (scenarios/grid/suite.yaml over scenarios/builtin/), in the suite's order.
const std::vector<GridCell>& BuiltinGrid();

// The names of the built-in scenes, sorted.
std::vector<std::string> BuiltinSceneNames();

// The built-in scenarios: the grid's cell names, in its order.
std::vector<std::string> BuiltinScenarioNames();
bool IsBuiltinScenario(const std::string& name);
// A cell as a scenario: its scene heard through its front end, named after the cell, its file
// "builtin:NAME". Throws InputError naming the built-ins for any other name.
Scenario LoadBuiltinScenario(const std::string& name);

// `scene` heard through `frontend` (a FrontEndTypes() name): the kind changes, every other key,
// the front ends' own settings included, stays as the scene gave it, as `frontend: KIND` would
// set it in the scene's file. Name, description and file are the scene's. Throws InputError for
// an unknown kind.
Scenario HearThrough(const Scenario& scene, const std::string& frontend);

}  // namespace diffloc
