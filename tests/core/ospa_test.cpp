// OSPA (core/ospa.h): issue 28's known answers (a perfect set scores 0, an empty one against one
// source scores c), the single-source case equal to the cut-off error, and the assignment against
// an exhaustive search; OSPA is a metric, so the triangle inequality must hold.
#include "core/ospa.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

namespace diffloc {
namespace {

TEST(Ospa, APerfectSetScoresZeroAndAnEmptyOneScoresTheCutoff) {
  const std::vector<Vec3> truths = {Vec3(1, 2, 1), Vec3(4, 0.5, 1.2)};
  const OspaResult perfect = Ospa({truths[1], truths[0]}, truths, 2.0);
  EXPECT_DOUBLE_EQ(perfect.distance, 0.0);
  EXPECT_EQ(perfect.estimate_of_truth, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(Ospa({}, {truths[0]}, 2.0).distance, 2.0);
  EXPECT_DOUBLE_EQ(Ospa({truths[0]}, {}, 2.0).distance, 2.0);  // a source that is not there
  EXPECT_DOUBLE_EQ(Ospa({}, {}, 2.0).distance, 0.0);
  const OspaResult none = Ospa({}, truths, 2.0);
  EXPECT_EQ(none.estimate_of_truth, (std::vector<int>{-1, -1}));
  EXPECT_EQ(none.error_of_truth, (std::vector<double>{2.0, 2.0}));
}

TEST(Ospa, OneSourceIsTheCutoffErrorOfTheWindow) {
  const Vec3 truth(1, 1, 1);
  EXPECT_DOUBLE_EQ(Ospa({Vec3(1.3, 1.4, 1)}, {truth}, 2.0).distance, 0.5);
  EXPECT_DOUBLE_EQ(Ospa({Vec3(5, 1, 1)}, {truth}, 2.0).distance, 2.0);  // beyond c: c
}

TEST(Ospa, MissingAndExtraEstimatesCostTheCutoffEach) {
  const std::vector<Vec3> truths = {Vec3(0, 0, 0), Vec3(3, 0, 0)};
  // One estimate 0.4 m from the second source: (0.4 + c) / 2.
  const OspaResult r = Ospa({Vec3(3, 0.4, 0)}, truths, 2.0);
  EXPECT_NEAR(r.distance, (0.4 + 2.0) / 2, 1e-12);
  EXPECT_EQ(r.estimate_of_truth, (std::vector<int>{-1, 0}));
  EXPECT_NEAR(r.error_of_truth[1], 0.4, 1e-12);
  EXPECT_NEAR(r.localization, 0.2, 1e-12);
  EXPECT_NEAR(r.cardinality, 1.0, 1e-12);
  // Order 2: sqrt((0.4² + c²) / 2).
  EXPECT_NEAR(Ospa({Vec3(3, 0.4, 0)}, truths, 2.0, 2.0).distance, std::sqrt((0.16 + 4.0) / 2),
              1e-12);
  EXPECT_THROW(Ospa({}, truths, 0.0), std::invalid_argument);
  EXPECT_THROW(Ospa({}, truths, 2.0, 0.5), std::invalid_argument);
}

// The smallest Σ cost over every injective map of rows to columns, by trying them all.
double Exhaustive(const std::vector<std::vector<double>>& cost) {
  const std::size_t rows = cost.size(), columns = cost.front().size();
  std::vector<int> order(columns);
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do {
    double sum = 0;
    for (std::size_t i = 0; i < rows; ++i) sum += cost[i][order[i]];
    best = std::min(best, sum);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(Ospa, TheHungarianAssignmentIsTheExhaustiveMinimum) {
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t columns = 1 + trial % 6, rows = 1 + (trial / 6) % columns;
    std::vector<std::vector<double>> cost(rows, std::vector<double>(columns));
    for (auto& row : cost)
      for (double& c : row) c = trial % 3 == 0 ? std::round(u(rng)) : u(rng);  // ties too
    const std::vector<int> column_of = MinimumCostAssignment(cost);
    ASSERT_EQ(column_of.size(), rows);
    double sum = 0;
    std::vector<bool> taken(columns, false);
    for (std::size_t i = 0; i < rows; ++i) {
      ASSERT_GE(column_of[i], 0);
      ASSERT_FALSE(taken[column_of[i]]) << "a column assigned twice";
      taken[column_of[i]] = true;
      sum += cost[i][column_of[i]];
    }
    EXPECT_NEAR(sum, Exhaustive(cost), 1e-9) << "trial " << trial;
  }
}

TEST(Ospa, IsSymmetricAndObeysTheTriangleInequality) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  std::uniform_int_distribution<int> size(0, 4);
  const auto set = [&] {
    std::vector<Vec3> s(size(rng));
    for (Vec3& p : s) p = Vec3(u(rng), u(rng), u(rng) * 0.5);
    return s;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<Vec3> a = set(), b = set(), c = set();
    const double ab = Ospa(a, b, 2.0).distance, ba = Ospa(b, a, 2.0).distance;
    EXPECT_NEAR(ab, ba, 1e-12);
    EXPECT_LE(ab, Ospa(a, c, 2.0).distance + Ospa(c, b, 2.0).distance + 1e-12) << trial;
    EXPECT_LE(ab, 2.0 + 1e-12);  // never more than c
  }
}

}  // namespace
}  // namespace diffloc
