#include "core/edge_points.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace diffloc {
namespace {

// Coordinate descent, the search ShortestTwoEdgePath replaced: each edge's point in turn at its
// equal-angle point for its neighbours.
bool Alternation(const EdgeLine& e0, const EdgeLine& e1, const Vec3& S, const Vec3& R,
                 std::array<double, 2>* t) {
  for (int iter = 0; iter < 100000; ++iter) {
    (*t)[0] = EqualAngleParameter(e0.a, e0.e, S, e1.a + (*t)[1] * e1.e);
    const double t1 = EqualAngleParameter(e1.a, e1.e, e0.a + (*t)[0] * e0.e, R);
    const double change = std::abs(t1 - (*t)[1]);
    (*t)[1] = t1;
    if (change < 1e-14 && iter > 0) return true;
  }
  return false;
}

double Length(const EdgeLine& e0, const EdgeLine& e1, const Vec3& S, const Vec3& R,
              const std::array<double, 2>& t) {
  const Vec3 A = e0.a + t[0] * e0.e, B = e1.a + t[1] * e1.e;
  return (A - S).norm() + (B - A).norm() + (R - B).norm();
}

TEST(ShortestTwoEdgePath, ParallelEdgesOfAThickWallUnfoldIntoOneStraightLine) {
  // Two vertical edges 1 m apart (a wall's end face), S and R √2 m from them: unfolded about
  // the edges, the path is a straight line whose heights grow with the unfolded distance.
  const EdgeLine e0{Vec3(0, 0, -5), Vec3::UnitZ()}, e1{Vec3(1, 0, -5), Vec3::UnitZ()};
  const Vec3 S(-1, -1, 0), R(2, -1, 2);
  std::array<double, 2> t{5, 5};
  ASSERT_EQ(ShortestTwoEdgePath(e0, e1, S, R, &t), TwoEdgeResult::kFound);
  const double r = std::sqrt(2.0), total = 2 * r + 1;
  EXPECT_NEAR(t[0] - 5, 2 * r / total, 1e-12);
  EXPECT_NEAR(t[1] - 5, 2 * (r + 1) / total, 1e-12);
}

TEST(ShortestTwoEdgePath, FindsTheAlternationsFixedPointOnSkewEdges) {
  // Random skew edges and end points: where the alternation converges, Newton's iterate is its
  // fixed point, and no point near it is shorter.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  auto point = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    const EdgeLine e0{point(), point().normalized()}, e1{point(), point().normalized()};
    const Vec3 S = point(), R = point();
    std::array<double, 2> newton{0, 0}, alternation{0, 0};
    const bool ok = ShortestTwoEdgePath(e0, e1, S, R, &newton) == TwoEdgeResult::kFound;
    if (!Alternation(e0, e1, S, R, &alternation)) continue;
    ASSERT_TRUE(ok) << "case " << k;
    EXPECT_NEAR(newton[0], alternation[0], 1e-9) << "case " << k;
    EXPECT_NEAR(newton[1], alternation[1], 1e-9) << "case " << k;
    const double L = Length(e0, e1, S, R, newton);
    for (double d0 : {-1e-4, 0.0, 1e-4})
      for (double d1 : {-1e-4, 0.0, 1e-4})
        EXPECT_GE(Length(e0, e1, S, R, {newton[0] + d0, newton[1] + d1}), L - 1e-12);
    ++compared;
  }
  EXPECT_GT(compared, 250);
}

TEST(ShortestTwoEdgePath, EdgesMeetingWhereTheLengthIsLeastHaveNoTwoEdgePath) {
  // A box corner: a top edge along x and a vertical edge meet at the origin; a source and a
  // receiver beyond the corner make the corner itself the shortest way, which is one point on
  // both edges, not a path over two.
  const EdgeLine top{Vec3(-2, 0, 0), Vec3::UnitX()}, vertical{Vec3(0, 0, -2), Vec3::UnitZ()};
  const Vec3 S(1, -1, 1), R(1, 1, 1);
  std::array<double, 2> t{1, 1};
  EXPECT_EQ(ShortestTwoEdgePath(top, vertical, S, R, &t), TwoEdgeResult::kAtCrossing);
  EXPECT_NEAR(t[0], 2, 1e-12);
  EXPECT_NEAR(t[1], 2, 1e-12);
}

TEST(ShortestTwoEdgePath, ALowerPointBeyondACrossingThatDrawsNewtonInIsFound) {
  // A box's top edge (along y) and vertical edge (along z) meet at X = (2.7, −3.1, 2); from the
  // edges' midpoints Newton's steps close in on X, but L is lower away from it (the least point
  // lies beyond the top edge's end, so there is no path over these two edges, but the search must
  // say so from the least point, not from X).
  const EdgeLine top{Vec3(2.7, -3.9, 2), Vec3::UnitY()},
      vertical{Vec3(2.7, -3.1, 0), Vec3::UnitZ()};
  const Vec3 S(3.5, 5.4, 1.2), R(3.5, -1.4, 0.6);
  std::array<double, 2> t{0.4, 1};
  ASSERT_EQ(ShortestTwoEdgePath(top, vertical, S, R, &t), TwoEdgeResult::kFound);
  const double L = Length(top, vertical, S, R, t);
  EXPECT_LT(L, Length(top, vertical, S, R, {0.8, 2}) - 1e-3);  // below the crossing's
  for (double d0 : {-1e-4, 0.0, 1e-4})
    for (double d1 : {-1e-4, 0.0, 1e-4})
      EXPECT_GE(Length(top, vertical, S, R, {t[0] + d0, t[1] + d1}), L - 1e-12);
  EXPECT_GT(t[0], 0.8);  // beyond the top edge's end at t = 0.8
}

TEST(ShortestTwoEdgePath, ALeastPointWithinResolutionOfACornerIsTheCorner) {
  // Two perpendicular ceiling edges of the cluttered room meeting at a corner X, as the search
  // unfolds them: the subgradient test misses X by 0.1 %, and no point 0.1 mm to 1 mm around X
  // is shorter than X by more than 1 µm; the search calls it the corner, not unconverged.
  const EdgeLine e0{Vec3(3.2, 2.1, 5.25), Vec3::UnitX()}, e1{Vec3(3.2, 2.9, 5.25), -Vec3::UnitY()};
  const Vec3 S(2, 5.5, 1.2), R(1.2, 11, 5.4);
  std::array<double, 2> t{0.8, 0.4};
  ASSERT_EQ(ShortestTwoEdgePath(e0, e1, S, R, &t), TwoEdgeResult::kAtCrossing);
  EXPECT_NEAR(t[0], 0, 1e-12);
  EXPECT_NEAR(t[1], 0.8, 1e-12);
  const double at_x = Length(e0, e1, S, R, t);
  for (double r : {1e-4, 1e-3})
    for (int k = 0; k < 64; ++k) {
      const double phi = 2 * std::numbers::pi * k / 64;
      EXPECT_GT(Length(e0, e1, S, R, {r * std::cos(phi), 0.8 + r * std::sin(phi)}), at_x - 1e-6);
    }
}

}  // namespace
}  // namespace diffloc
