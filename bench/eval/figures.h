// diffloc: the figures of DESIGN §13, assembled from a scenario run or a results folder and drawn
// by diffloc::render (`diffloc render`, and the main command into results/figures/).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/image.h"

namespace diffloc {

// The figure kinds `diffloc render` knows, and whether each needs --scenario (else --results).
const std::vector<std::string>& FigureKinds();
bool FigureNeedsScenario(const std::string& kind);

struct FigureRequest {
  std::string kind;
  std::string scenario;           // built-in name or YAML (scene-*, error-time, onsets)
  std::uint64_t seed = 0;         // 0: the scenario's own
  std::filesystem::path results;  // a `diffloc bench` output folder (nd-sweep, suite)
  int width = 1600, height = 1000;
};

// Renders one figure. Throws InputError for an unknown kind, a missing input, or results files
// without the rows the figure needs (naming the file).
render::Image RenderFigure(const FigureRequest& request);

}  // namespace diffloc
