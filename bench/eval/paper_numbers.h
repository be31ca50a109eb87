// diffloc: An et al.'s Table I, the numbers the suite prints beside its own.
#pragma once

#include <optional>
#include <string>

namespace diffloc {

// Average L2 error (m) of RA-SSL and DA-SSL, and for the moving source's NLOS part (NaN where the
// paper gives none). The paper's numbers are means over the windows with an estimate.
struct PaperRow {
  double ra, da, ra_nlos, da_nlos;
};

// The paper case a scenario reproduces: a built-in's scene (scenarios/scenario_grid.h), any other
// scenario's own name.
std::string PaperCase(const std::string& scenario);

// The paper's row for the case `scenario` reproduces, or nullopt.
std::optional<PaperRow> PaperNumbers(const std::string& scenario);

}  // namespace diffloc
