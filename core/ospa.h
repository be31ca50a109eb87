// diffloc: the optimal sub-pattern assignment (OSPA) distance between a set of estimated source
// positions and the set of true ones (Schuhmacher, Vo & Vo, IEEE Trans. Signal Processing 56(8),
// 2008) — the score of a window when several sources may sound at once (issue 28). With one true
// source and at most one estimate it is DESIGN §8's cut-off error of that window.
#pragma once

#include <vector>

#include "core/mesh.h"

namespace diffloc {

struct OspaResult {
  // d_p^(c)(X, Y) = [ (1/n) ( min_π Σ_{i ≤ m} d_c(x_i, y_π(i))^p + c^p (n − m) ) ]^(1/p),
  // m = min(|X|, |Y|), n = max(|X|, |Y|), d_c(x, y) = min(c, ‖x − y‖); 0 when both sets are empty.
  double distance = 0;
  // Its two parts, which sum to distance^p: the assigned pairs' (1/n) Σ d_c^p and the
  // cardinality's (1/n) c^p (n − m).
  double localization = 0, cardinality = 0;
  // For each true position, the index of the estimate assigned to it, or −1 (more truths than
  // estimates); and for each, the assigned pair's d_c (c when unassigned).
  std::vector<int> estimate_of_truth;
  std::vector<double> error_of_truth;
};

// OSPA of order `order` (≥ 1) with cut-off `cutoff_m` (> 0) between `estimates` and `truths`; the
// assignment minimises Σ d_c^p exactly (the Hungarian method). Throws std::invalid_argument for an
// order below 1 or a cut-off that is not positive.
OspaResult Ospa(const std::vector<Vec3>& estimates, const std::vector<Vec3>& truths,
                double cutoff_m, double order = 1.0);

// The assignment minimising Σ_i cost[i][assigned(i)] over injective maps from the rows to the
// columns of a rows × columns matrix with rows ≤ columns; result[i] is row i's column.
std::vector<int> MinimumCostAssignment(const std::vector<std::vector<double>>& cost);

}  // namespace diffloc
