// diffloc: the figures of DESIGN §13, assembled from a scenario run or a results folder and drawn
// by diffloc::render (`diffloc render`, and the main command into results/figures/).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/localizer.h"
#include "core/mesh.h"
#include "core/trajectory.h"
#include "render/image.h"
#include "scenarios/simulation.h"

namespace diffloc {

// The figure kinds `diffloc render` knows, whether each needs --scenario (else --results), and
// whether it can be drawn from a user's own data instead (OwnData).
const std::vector<std::string>& FigureKinds();
bool FigureNeedsScenario(const std::string& kind);
bool FigureTakesOwnData(const std::string& kind);

// A user's own data, drawn in place of a scenario's run (scene-*, error-time): each part
// optional, as the figure allows. `name` titles the figure (e.g. the mesh file's name).
struct OwnData {
  std::string name;
  std::optional<Mesh> mesh;                              // scene-*: required
  std::optional<Trajectory> poses;                       // the array: a fixed pose or a track
  std::optional<std::vector<WindowEstimate>> estimates;  // error-time: required
  std::optional<std::vector<TruthSample>> truth;         // error-time: required
};

struct FigureRequest {
  std::string kind;
  std::string scenario;           // built-in name or YAML (scene-*, error-time, onsets)
  std::optional<OwnData> own;     // in place of `scenario`
  std::uint64_t seed = 0;         // 0: the scenario's own
  std::filesystem::path results;  // a `diffloc bench` output folder (nd-sweep, suite)
  int width = 1600, height = 1000;
};

// Renders one figure. Throws InputError for an unknown kind, a missing input (naming the option
// that gives it), or results files without the rows the figure needs (naming the file).
render::Image RenderFigure(const FigureRequest& request);

}  // namespace diffloc
