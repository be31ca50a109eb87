// The particle filter (DESIGN §5.3–5.5): particles in free space, the weights of the sum and
// the product, the first draw, and the delay factor's known answers in a shoebox.
#include "core/particle_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/backward_tracer.h"
#include "core/error.h"
#include "core/free_space.h"
#include "core/localizer.h"
#include "core/propagation_paths.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

// The paper's room, its ray caster and the robot's array position, as most tests here need them.
struct PaperRoomWorld {
  Mesh mesh = BuildRoomMesh(PaperRoom());
  std::shared_ptr<const RayCaster> caster = std::make_shared<const RayCaster>(mesh);
  Vec3 array{3.5, 1.4, 0.6};
};

// A tree of one primary segment from `from` to `to`.
RayPathTree OneRay(const Vec3& from, const Vec3& to) {
  RayPathTree tree;
  tree.segments.push_back({from, to, 0.0, RayKind::kPrimary, -1, -1});
  return tree;
}

TEST(ParticleFilter, ParticlesStayInFreeSpaceAwayFromTheArray) {
  const PaperRoomWorld world;
  ParticleFilterOptions options;
  options.N_p = 500;
  ParticleFilter filter(world.mesh.Bounds(), world.caster, options, 3);
  const Vec3& array = world.array;
  filter.Update({}, array);  // no trees: uniform weights; particles drawn, moved, resampled
  for (const Vec3& x : filter.particles()) {
    EXPECT_GE((x - array).norm(), options.r_0 - 1e-9);
    EXPECT_TRUE(Box3(Vec3::Constant(0.1), Vec3(6.9, 6.9, 2.9)).contains(x));
  }
}

TEST(ParticleFilter, WeightsOfSumAndProduct) {
  const PaperRoomWorld world;
  const Vec3& array = world.array;
  RayPathTree tree = OneRay(array, array + Vec3(0, 4, 0));
  ParticleFilterOptions sum;
  sum.likelihood = Likelihood::kSum;
  const ParticleFilter paper(world.mesh.Bounds(), world.caster, sum, 3);
  // Sum: a particle on a tree's ray at its foot scores 1 per tree; far away, about 0.
  EXPECT_NEAR(paper.Weight(array + Vec3(0, 2, 0), {tree, tree}), 2.0, 1e-12);
  EXPECT_LT(paper.Weight(array + Vec3(3, 2, 0), {tree}), 1e-6);
  // σ(ℓ) = σ_w + ℓ tan σ_θ: the same offset costs less farther along the ray.
  EXPECT_GT(paper.Weight(array + Vec3(0.4, 3.5, 0), {tree}),
            paper.Weight(array + Vec3(0.4, 0.6, 0), {tree}));
  // g_n at a known offset: 0.3 m off the ray, 2 m along it: σ = 0.3 + 2 tan 5°.
  const double sigma = 0.3 + 2 * std::tan(5 * std::numbers::pi / 180);
  EXPECT_NEAR(paper.TreeScores(array + Vec3(0.3, 2, 0), {tree}).front(),
              std::exp(-0.09 / (2 * sigma * sigma)), 1e-12);
  // Product: Π (ε + g_n); a point no tree explains keeps ε per tree instead of 0.
  ParticleFilterOptions product;
  product.epsilon = 0.2;
  const ParticleFilter ours(world.mesh.Bounds(), world.caster, product, 3);
  EXPECT_NEAR(ours.Weight(array + Vec3(0, 2, 0), {tree, tree}), 1.2 * 1.2, 1e-12);
  EXPECT_NEAR(ours.Weight(array + Vec3(3, 2, 0), {tree, tree}), 0.2 * 0.2, 1e-6);
  // The product ranks the point both trees explain above a point only one explains; the sum of
  // a tree counted twice cannot tell "explained twice" from "explained by two".
  const RayPathTree other = OneRay(array, array + Vec3(2, 2, 0));
  const Vec3 meet = array + Vec3(2, 2, 0), one_only = array + Vec3(0, 3, 0);
  tree.segments.front().end = array + Vec3(2, 4, 0);  // passes the meeting point too
  EXPECT_GT(ours.Weight(meet, {tree, other}) / ours.Weight(one_only, {tree, other}), 4.0);
}

// σ_θ per tree (issue 24, DESIGN §6.6): under `observed` a tree's reported spread replaces σ_θ,
// under `widened` only a wider one does, under `sigma_theta` (the paper's way) it is ignored.
TEST(ParticleFilter, ATreesReportedSpreadSetsItsWidth) {
  const PaperRoomWorld world;
  const Vec3 &array = world.array, x = array + Vec3(0.3, 2, 0);
  RayPathTree tree = OneRay(array, array + Vec3(0, 4, 0));
  auto score = [&](DirectionSpread use, std::optional<double> spread_deg) {
    ParticleFilterOptions o;
    o.direction_spread = use;
    tree.spread_deg = spread_deg;
    return ParticleFilter(world.mesh.Bounds(), world.caster, o, 3).TreeScores(x, {tree}).front();
  };
  auto expected = [](double deg) {
    const double sigma = 0.3 + 2 * std::tan(deg * std::numbers::pi / 180);
    return std::exp(-0.09 / (2 * sigma * sigma));
  };
  EXPECT_NEAR(score(DirectionSpread::kObserved, 20.0), expected(20), 1e-12);
  EXPECT_NEAR(score(DirectionSpread::kObserved, 2.0), expected(2), 1e-12);
  EXPECT_NEAR(score(DirectionSpread::kObserved, std::nullopt), expected(5), 1e-12);
  EXPECT_NEAR(score(DirectionSpread::kWidened, 20.0), expected(20), 1e-12);
  EXPECT_NEAR(score(DirectionSpread::kWidened, 2.0), expected(5), 1e-12);
  EXPECT_NEAR(score(DirectionSpread::kSigmaTheta, 20.0), expected(5), 1e-12);
}

// Motion never enters a solid and never clamps into the r_0 ball: after 100 windows in the paper
// room (the box 1.6 × 0.8 × 2 m at its centre) no particle is inside the box or within r_0 of the
// array, by the free-space test and by the box's own extent.
TEST(ParticleFilter, HundredWindowsLeaveNoParticleInsideTheObstacle) {
  const PaperRoomWorld world;
  ParticleFilterOptions options;
  options.N_p = 300;
  options.sigma_m = 0.4;  // large moves, so that many try to cross the box
  ParticleFilter filter(world.mesh.Bounds(), world.caster, options, 11);
  const Vec3& array = world.array;
  // One tree along the box's front face pulls particles towards it.
  const RayPathTree tree = OneRay(array, Vec3(3.5, 3.1, 0.6));
  const Box3 obstacle(Vec3(2.7, 3.1, 0.0), Vec3(4.3, 3.9, 2.0));
  for (int window = 0; window < 100; ++window) filter.Update({tree}, array);
  for (const Vec3& x : filter.particles()) {
    EXPECT_TRUE(InFreeSpace(*world.caster, x)) << x.transpose();
    EXPECT_FALSE(obstacle.contains(x)) << x.transpose();
    EXPECT_GE((x - array).norm(), options.r_0) << x.transpose();
  }
}

// The default draw puts new particles near the window's rays: on the first window every particle
// lies within a few σ(ℓ) of a segment of the one tree, none elsewhere in the room.
TEST(ParticleFilter, FirstDrawNearTheRays) {
  const PaperRoomWorld world;
  ParticleFilterOptions options;
  options.N_p = 400;
  ParticleFilter filter(world.mesh.Bounds(), world.caster, options, 5);
  const Vec3 &array = world.array, end(1.0, 1.4, 0.6);
  const RayPathTree tree = OneRay(array, end);
  filter.Update({tree}, array);
  double farthest = 0;
  for (const Vec3& x : filter.particles()) {
    const double along =
        std::clamp((x - array).dot(end - array) / (end - array).squaredNorm(), 0.0, 1.0);
    farthest = std::max(farthest, (x - (array + along * (end - array))).norm());
  }
  // σ(ℓ) ≤ 0.3 + 2.5 tan 5° = 0.52 m; after one move of σ_m = 0.15 m, 4.5σ of both is 2.5 m. A
  // uniform draw in the 7 × 7 × 3 m room would put particles up to 6 m off the ray.
  EXPECT_LT(farthest, 2.5);
  options.draw = ParticleDraw::kUniform;
  ParticleFilter uniform(world.mesh.Bounds(), world.caster, options, 5);
  uniform.Update({tree}, array);
  double far_uniform = 0;
  for (const Vec3& x : uniform.particles())
    far_uniform = std::max(far_uniform, std::abs(x.y() - 1.4));
  EXPECT_GT(far_uniform, 3.0);
}

// A mesh with no free space (a box whose normals face into the solid: every point sees back
// faces) is an error that says so, not a silent point inside a solid.
TEST(ParticleFilter, NoFreeSpaceIsAnError) {
  BoxRoom room;
  room.size = Vec3(4, 4, 3);
  Mesh mesh = BuildRoomMesh(room);
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);  // normals out of the room
  mesh.ComputeNormals();
  const auto caster = std::make_shared<const RayCaster>(mesh);
  ParticleFilterOptions options;
  options.uniform_tries = 200;
  ParticleFilter filter(mesh.Bounds(), caster, options, 1);
  try {
    filter.Update({}, Vec3(2, 2, 1));
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no point of free space"), std::string::npos);
  }
}

// Every path from S to R up to `max_order` (reflections and diffractions), traced back from R with
// `N_d` diffraction rays as exact directions, and the paths' true delays after the first as one
// burst.
struct TracedPaths {
  std::size_t paths = 0;
  std::vector<RayPathTree> trees;
  BurstDelays burst;
};

TracedPaths TraceTruePaths(const Mesh& mesh, const Vec3& S, const Vec3& R, int max_order, int N_d) {
  PathOptions po;
  po.max_order = max_order;
  const auto paths = PathFinder(mesh, po).Find(S, R);
  double first = 1e9;
  for (const PropagationPath& p : paths) first = std::min(first, p.delay_s);
  std::vector<WorldDirection> directions;
  for (const PropagationPath& p : paths)
    directions.push_back({p.arrival_dir, 1.0, (p.delay_s - first) * 1e3, 0});
  TracerOptions to;
  to.N_d = N_d;
  to.max_order = max_order;
  BackwardTracer tracer(mesh, to);
  TracedPaths out;
  out.paths = paths.size();
  std::vector<int> tree_of;
  out.trees = tracer.Trace(R, directions, nullptr, &tree_of);
  for (std::size_t i = 0; i < directions.size(); ++i)
    if (tree_of[i] >= 0) out.burst.arrivals.push_back({tree_of[i], *directions[i].delay_ms * 1e-3});
  return out;
}

// A shoebox with its direct path and six first-order reflections, traced back from the array,
// and their true delays after the direct sound as one burst.
struct Shoebox {
  Mesh mesh;
  Vec3 S = Vec3(4.5, 3.5, 1.2), R = Vec3(1.5, 1.5, 0.8);
  std::vector<RayPathTree> trees;
  BurstDelays burst;
};

Shoebox MakeShoebox() {
  Shoebox b;
  b.mesh = BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)});
  TracedPaths traced = TraceTruePaths(b.mesh, b.S, b.R, 1, 0);
  b.trees = std::move(traced.trees);
  b.burst = std::move(traced.burst);
  return b;
}

TEST(ParticleFilter, DelayFactorIsFullAtTheSourceAndLowerElsewhere) {
  const Shoebox b = MakeShoebox();
  ASSERT_EQ(b.burst.arrivals.size(), 7u);
  ParticleFilterOptions o;
  o.speed_of_sound = 343.0;  // the path finder's default speed of sound
  ParticleFilter filter(b.mesh.Bounds(), std::make_shared<RayCaster>(b.mesh), o, 1);
  // At the source every tree passes through it and every residual vanishes: Σ_n 1 · log(1 + ε_τ).
  const double full = 7 * std::log(1 + o.epsilon_tau);
  EXPECT_NEAR(filter.DelayLogFactor(b.S, b.trees, {b.burst}), full, 0.02 * full);
  // Delays that fit no point: every arrival 2 ms later than the last one's.
  BurstDelays wrong = b.burst;
  for (std::size_t i = 0; i < wrong.arrivals.size(); ++i) wrong.arrivals[i].tau_s = 2e-3 * i;
  EXPECT_LT(filter.DelayLogFactor(b.S, b.trees, {wrong}), 0.0);
  // One burst with one delay carries no information; delays off: nothing.
  BurstDelays one{{b.burst.arrivals.front()}};
  EXPECT_EQ(filter.DelayLogFactor(b.S, b.trees, {one}), 0.0);
  ParticleFilterOptions off = o;
  off.delays = DelayUse::kOff;
  ParticleFilter without(b.mesh.Bounds(), std::make_shared<RayCaster>(b.mesh), off, 1);
  EXPECT_EQ(without.DelayLogFactor(b.S, b.trees, {b.burst}), 0.0);
  // The weight multiplies in the factor.
  EXPECT_NEAR(std::log(filter.Weight(b.S, b.trees, {b.burst}) / filter.Weight(b.S, b.trees)),
              filter.DelayLogFactor(b.S, b.trees, {b.burst}), 1e-9);
}

// Issue 11's known answer: around the L corridor's corner every backward tree passes the
// corner's edge, so directions alone leave the edge scoring near the source; the true paths'
// exact delays tell them apart. The cone is sampled finely (N_d = 20, rays a few degrees apart):
// with N_d = 5 no ray of some trees passes near the source, and the delay factor there is
// −1.76 instead of the full 1.64 (the model gap README's L corridor passage describes).
TEST(ParticleFilter, ExactDelaysTellTheSourceAroundACornerFromTheCornersEdge) {
  const BoxRoom room = *BuiltinRoom("l-corridor");
  Mesh mesh = BuildRoomMesh(room);
  const Vec3 S(7.0, 6.0, 1.2), R(1.5, 1.0, 0.6);  // l-corridor-clap's source and robot
  const Vec3 E(6.0, 2.0, 1.0);  // on the corner's edge (x = 6, y = 2), between S and R in height
  const TracedPaths traced = TraceTruePaths(mesh, S, R, 2, 20);
  const std::vector<RayPathTree>& trees = traced.trees;
  const BurstDelays& burst = traced.burst;
  ASSERT_GE(traced.paths, 2u);
  ASSERT_GE(burst.arrivals.size(), 2u);
  ParticleFilterOptions o;
  o.speed_of_sound = 343.0;  // the path finder's default speed of sound
  ParticleFilter filter(mesh.Bounds(), std::make_shared<RayCaster>(mesh), o, 1);
  const double without = std::log(filter.Weight(S, trees) / filter.Weight(E, trees));
  const double with = std::log(filter.Weight(S, trees, {burst}) / filter.Weight(E, trees, {burst}));
  std::printf(
      "L corner: %zu paths, %zu trees with delays; log W(S)/W(edge) %.2f without delays, "
      "%.2f with\n",
      traced.paths, burst.arrivals.size(), without, with);
  // At the source every tree's delay fits: the factor is the full Σ_n log(1 + ε_τ); at the edge
  // the legs beyond it are missing and the factor falls below 0.
  const double full = static_cast<double>(burst.arrivals.size()) * std::log(1 + o.epsilon_tau);
  EXPECT_NEAR(filter.DelayLogFactor(S, trees, {burst}), full, 0.01 * full);
  EXPECT_LT(filter.DelayLogFactor(E, trees, {burst}), 0.0);
  // So the delays widen the source's lead over the edge by more than e³.
  EXPECT_GT(with, without + 3.0);
}

TEST(ParticleFilter, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(ParticleFilterOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
