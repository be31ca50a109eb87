#include "bench/eval/paper_numbers.h"

#include <cmath>
#include <map>

#include "scenarios/scenario_grid.h"

namespace diffloc {

std::string PaperCase(const std::string& scenario) {
  for (const GridCell& cell : BuiltinGrid())
    if (cell.name == scenario) return cell.scene;
  return scenario;
}

std::optional<PaperRow> PaperNumbers(const std::string& scenario) {
  static const std::map<std::string, PaperRow> kRows = {
      {"static-clap-nlos", {1.4, 0.6, NAN, NAN}},
      {"static-speech-nlos", {1.12, 0.82, NAN, NAN}},
      {"moving-clap", {1.15, 0.7, 1.83, 0.95}},
  };
  const auto it = kRows.find(PaperCase(scenario));
  if (it == kRows.end()) return std::nullopt;
  return it->second;
}

}  // namespace diffloc
