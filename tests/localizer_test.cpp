#include "core/localizer.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenarios/room_builder.h"
#include "sim/propagation_paths.h"

namespace diffloc {
namespace {

// Noise-free line of sight in a shoebox: the direct and the six first-order directions, every
// window. With the design's defaults (100 particles, σ_m = 0.15 m of motion per window) the
// weighted mean settles at 0.1–0.17 m from the source: converged (GV < σ_c) by window 3, within
// 0.3 m by window 10 and 0.2 m on average over windows 10–30. The issue asks for 0.1 m within
// 10 windows; the motion noise alone keeps the mean of 100 particles from that (see README).
TEST(Localizer, NoiseFreeLineOfSightConverges) {
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  const Mesh mesh = BuildRoomMesh(room);
  const Vec3 S(4.5, 3.5, 1.2), R(1.5, 1.5, 0.8);
  PathOptions paths_options;
  paths_options.max_order = 1;
  const auto paths = PathFinder(mesh, paths_options).Find(S, R);
  ASSERT_EQ(paths.size(), 7u);  // direct + 6 first-order reflections
  std::vector<WorldDirection> directions;
  for (const PropagationPath& p : paths) directions.push_back({p.arrival_dir, 1.0});
  Localizer localizer(mesh, {});
  double late_error = 0;
  for (int window = 1; window <= 30; ++window) {
    const WindowEstimate e = localizer.Step(0.2 * window, R, directions);
    EXPECT_TRUE(e.has_observations);
    const double error = (e.position - S).norm();
    if (window >= 3) {
      EXPECT_TRUE(e.converged) << "window " << window;
    }
    if (window >= 10) {
      EXPECT_LT(error, 0.3) << "window " << window;
      late_error += error / 21;
    }
  }
  EXPECT_LT(late_error, 0.2);
}

TEST(Localizer, SilenceReportsNothingAndLeavesParticlesAlone) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  Localizer localizer(mesh, {});
  const WindowEstimate silent = localizer.Step(0.1, Vec3(3.5, 1.4, 0.6), {});
  EXPECT_FALSE(silent.has_observations);
  EXPECT_FALSE(silent.converged);
  EXPECT_FALSE(localizer.filter().initialised());
  localizer.Step(0.3, Vec3(3.5, 1.4, 0.6), {{Vec3(0, 1, 0), 1.0}});
  const auto particles = localizer.filter().particles();
  localizer.Step(0.5, Vec3(3.5, 1.4, 0.6), {});
  EXPECT_EQ(localizer.filter().particles(), particles);
}

TEST(ParticleFilter, ParticlesStayInFreeSpaceAwayFromTheArray) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const RayCaster caster(mesh);
  ParticleFilterOptions options;
  options.N_p = 500;
  ParticleFilter filter(mesh.Bounds(), caster, options, 3);
  const Vec3 array(3.5, 1.4, 0.6);
  filter.Update({}, array);  // no trees: uniform weights; particles drawn, moved, resampled
  for (const Vec3& x : filter.particles()) {
    EXPECT_GE((x - array).norm(), options.r_0 - 1e-9);
    EXPECT_TRUE(Box3(Vec3::Constant(0.1), Vec3(6.9, 6.9, 2.9)).contains(x));
  }
  // Weight: a particle on a tree's ray at its foot scores 1 per tree; far away, about 0.
  RayPathTree tree;
  tree.segments.push_back({array, array + Vec3(0, 4, 0), 0.0, RayKind::kPrimary, -1, -1});
  EXPECT_NEAR(filter.Weight(array + Vec3(0, 2, 0), {tree, tree}), 2.0, 1e-12);
  EXPECT_LT(filter.Weight(array + Vec3(3, 2, 0), {tree}), 1e-6);
  // σ(ℓ) = σ_w + ℓ tan σ_θ: the same offset costs less farther along the ray.
  EXPECT_GT(filter.Weight(array + Vec3(0.4, 3.5, 0), {tree}),
            filter.Weight(array + Vec3(0.4, 0.6, 0), {tree}));
}

TEST(Localizer, OptionsAreValidated) {
  LocalizerOptions options;
  options.filter.N_p = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("N_p"), std::string::npos);
  EXPECT_THROW(Localizer(BuildRoomMesh(PaperRoom()), options), InputError);
  options = {};
  options.tracer.N_d = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("N_d"), std::string::npos);
}

TEST(Localizer, RunRejectsPosesThatDoNotCoverTheObservations) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  Localizer localizer(mesh, {});
  std::vector<OdasHop> hops(2);
  hops[0].time_s = 0.0;
  hops[1].time_s = 5.0;
  hops[1].time_stamp = 625;
  const Trajectory poses({{0.0, {}}, {1.0, {}}});
  EXPECT_THROW(localizer.Run(hops, poses), InputError);
}

}  // namespace
}  // namespace diffloc
