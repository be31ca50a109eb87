// The bench's measure of what a front end reports during a burst (issue 5), on a hand-made
// stream whose answer is known.
#include "bench/eval/arrival_classification.h"

#include <gtest/gtest.h>

namespace diffloc {
namespace {

TEST(ArrivalClassification, CountsFirstAnyAndAllAgainstTheNearestPath) {
  PropagationPath edge, surface;
  edge.arrival_dir = Vec3::UnitY();
  edge.diffractions = 1;
  surface.arrival_dir = Vec3::UnitZ();
  surface.reflections = 1;
  const std::vector<PropagationPath> paths = {edge, surface};

  SimulationResult sim;
  const Vec3 off = Vec3(1, 0, 0);  // 90° from both paths
  auto hop = [&](bool active, std::vector<ObservedDirection> d) {
    const long long h = static_cast<long long>(sim.observed.hops.size());
    sim.observed.hops.push_back({h, std::move(d)});
    sim.truth.push_back({h * 0.008, Vec3::Zero(), active, false});
  };
  for (int i = 0; i < 20; ++i) hop(false, {{off, 0.05}});  // silence: noise peaks only
  // Burst 1: a weak edge peak first (below the onset level), then the surface, then the edge.
  hop(true, {{Vec3::UnitY(), 0.2}, {off, 0.05}});
  hop(true, {{Vec3(0, 0.05, 1).normalized(), 0.8}, {Vec3::UnitY(), 0.1}});
  hop(true, {{Vec3::UnitY(), 0.5}});
  for (int i = 0; i < 20; ++i) hop(false, {{off, 0.05}});
  // Burst 2: the edge first and strongest; a direction near no path.
  hop(true, {{Vec3(0.05, 1, 0).normalized(), 0.9}, {off, 0.4}});
  for (int i = 0; i < 20; ++i) hop(false, {{off, 0.05}});

  const ArrivalClasses a = ClassifyArrivals(sim, paths, 0.3, 10.0, 0.0);
  EXPECT_EQ(a.claps, 2);
  EXPECT_EQ(a.first_surface, 1);  // burst 1: the 0.2 edge peak is below the threshold
  EXPECT_EQ(a.first_edge, 1);     // burst 2
  EXPECT_EQ(a.first_unexplained, 0);
  EXPECT_EQ(a.any_edge, 2);
  EXPECT_EQ(a.directions, 4);  // 0.8, 0.5, 0.9, 0.4
  EXPECT_EQ(a.edge, 2);
  EXPECT_EQ(a.surface, 1);
  EXPECT_EQ(a.unexplained, 1);
  EXPECT_DOUBLE_EQ(a.silent_energy_p99, 0.05);
  EXPECT_DOUBLE_EQ(a.burst_energy_median, 0.9);  // of {0.8, 0.9}, the upper middle

  // Every peak counts at threshold 0; the onset still needs twice the silent p99 (0.1).
  const ArrivalClasses all = ClassifyArrivals(sim, paths, 0.0, 10.0, 0.0);
  EXPECT_EQ(all.first_edge, 2);  // burst 1 now starts with the 0.2 edge peak
  EXPECT_EQ(all.directions, 7);
}

}  // namespace
}  // namespace diffloc
