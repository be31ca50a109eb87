#include "core/ospa.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace diffloc {

std::vector<int> MinimumCostAssignment(const std::vector<std::vector<double>>& cost) {
  const int rows = static_cast<int>(cost.size());
  if (rows == 0) return {};
  const int columns = static_cast<int>(cost.front().size());
  if (rows > columns) throw std::invalid_argument("MinimumCostAssignment: more rows than columns");
  // The Hungarian method with row and column potentials u, v (1-based, column 0 a sentinel):
  // each row in turn is added along a shortest augmenting path of reduced costs
  // cost[i][j] − u[i] − v[j] ≥ 0, O(rows² · columns).
  const double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0.0), v(columns + 1, 0.0);
  std::vector<int> row_of(columns + 1, 0), way(columns + 1, 0);
  for (int i = 1; i <= rows; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::vector<double> least(columns + 1, kInf);
    std::vector<bool> used(columns + 1, false);
    do {
      used[j0] = true;
      const int i0 = row_of[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= columns; ++j) {
        if (used[j]) continue;
        const double reduced = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (reduced < least[j]) {
          least[j] = reduced;
          way[j] = j0;
        }
        if (least[j] < delta) {
          delta = least[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= columns; ++j) {
        if (used[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          least[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {  // flip the augmenting path
      const int j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column_of(rows, -1);
  for (int j = 1; j <= columns; ++j)
    if (row_of[j] > 0) column_of[row_of[j] - 1] = j - 1;
  return column_of;
}

OspaResult Ospa(const std::vector<Vec3>& estimates, const std::vector<Vec3>& truths,
                double cutoff_m, double order) {
  if (!(order >= 1)) throw std::invalid_argument("OSPA: the order must be >= 1");
  if (!(cutoff_m > 0)) throw std::invalid_argument("OSPA: the cut-off must be > 0");
  OspaResult r;
  r.estimate_of_truth.assign(truths.size(), -1);
  r.error_of_truth.assign(truths.size(), cutoff_m);
  const std::size_t n = std::max(estimates.size(), truths.size());
  if (n == 0) return r;
  // Rows: the smaller set, so that every row is assigned.
  const bool truths_are_rows = truths.size() <= estimates.size();
  const std::vector<Vec3>& row_set = truths_are_rows ? truths : estimates;
  const std::vector<Vec3>& column_set = truths_are_rows ? estimates : truths;
  const auto d_c = [&](const Vec3& a, const Vec3& b) { return std::min(cutoff_m, (a - b).norm()); };
  std::vector<std::vector<double>> cost(row_set.size(), std::vector<double>(column_set.size()));
  for (std::size_t i = 0; i < row_set.size(); ++i)
    for (std::size_t j = 0; j < column_set.size(); ++j)
      cost[i][j] = std::pow(d_c(row_set[i], column_set[j]), order);
  const std::vector<int> column_of = MinimumCostAssignment(cost);
  double assigned = 0;
  for (std::size_t i = 0; i < row_set.size(); ++i) {
    const int j = column_of[i];
    assigned += cost[i][j];
    const std::size_t truth = truths_are_rows ? i : static_cast<std::size_t>(j);
    const int estimate = truths_are_rows ? j : static_cast<int>(i);
    r.estimate_of_truth[truth] = estimate;
    r.error_of_truth[truth] = d_c(truths[truth], estimates[estimate]);
  }
  const double m = static_cast<double>(row_set.size());
  r.localization = assigned / n;
  r.cardinality = std::pow(cutoff_m, order) * (n - m) / n;
  r.distance = std::pow(r.localization + r.cardinality, 1.0 / order);
  return r;
}

}  // namespace diffloc
