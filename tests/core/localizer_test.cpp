// The localizer (DESIGN §5): noise-free line of sight under both likelihoods, a spurious
// arrival, silence, and what it rejects.
#include "core/localizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/propagation_paths.h"
#include "scenarios/localizer_preset.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

// Noise-free line of sight in a shoebox: the direct and the six first-order directions, every
// window (issue 4's test as first specified).
struct LosRun {
  double error_at_10 = 0;   // window 10
  double late_mean = 0;     // mean over windows 10–30
  int converged_from = -1;  // first window of an unbroken run of estimates to window 30
};

// The shoebox scene: a 6 × 5 × 3 m room, source S, array R, and the exact directions of the direct
// path and the six first-order reflections.
struct ShoeboxScene {
  Mesh mesh;
  Vec3 S{4.5, 3.5, 1.2}, R{1.5, 1.5, 0.8};
  std::vector<WorldDirection> directions;
};

ShoeboxScene ShoeboxLos() {
  ShoeboxScene scene;
  scene.mesh = BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)});
  PathOptions paths_options;
  paths_options.max_order = 1;
  const auto paths = PathFinder(scene.mesh, paths_options).Find(scene.S, scene.R);
  EXPECT_EQ(paths.size(), 7u);  // direct + 6 first-order reflections
  for (const PropagationPath& p : paths) scene.directions.push_back({p.arrival_dir, 1.0});
  return scene;
}

LosRun RunShoeboxLos(Preset preset, std::uint64_t seed,
                     const std::vector<WorldDirection>& extra = {}) {
  const ShoeboxScene scene = ShoeboxLos();
  const Mesh& mesh = scene.mesh;
  const Vec3 &S = scene.S, &R = scene.R;
  std::vector<WorldDirection> directions = extra;
  directions.insert(directions.end(), scene.directions.begin(), scene.directions.end());
  LocalizerOptions options = PresetOptions(preset);
  options.seed = seed;
  Localizer localizer(mesh, options);
  LosRun run;
  for (int window = 1; window <= 30; ++window) {
    const WindowEstimate e = localizer.Step(0.2 * window, R, directions);
    EXPECT_TRUE(e.has_observations);
    const double error = (e.position - S).norm();
    if (!e.converged) run.converged_from = -1;
    if (e.converged && run.converged_from < 0) run.converged_from = window;
    if (window == 10) run.error_at_10 = error;
    if (window >= 10) run.late_mean += error / 21;
  }
  return run;
}

// The default preset settles: < 0.1 m at window 10 on at least 9 of seeds 1–10, and a mean under
// 0.1 m over windows 10–30 on every seed (measured: 0.015–0.117 m at window 10, 9 of 10 below
// 0.1 m; 0.035–0.084 m over windows 10–30). With the particles drawn uniformly instead of near the
// rays (draw: uniform) the product alone reaches 0.1 m by window 10 on 5 of the 10 seeds: the
// cloud needs 10–17 windows to walk in from the uniform draw at σ_m = 0.15 m a window.
TEST(Localizer, NoiseFreeLineOfSightConvergesWithTheProductLikelihood) {
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const LosRun run = RunShoeboxLos(Preset::kDiffloc, seed);
    std::printf("diffloc seed %2d: window 10 %.3f m, windows 10-30 %.3f m, converged from %d\n",
                static_cast<int>(seed), run.error_at_10, run.late_mean, run.converged_from);
    within += run.error_at_10 < 0.1;
    EXPECT_LT(run.late_mean, 0.1) << "seed " << seed;
    EXPECT_GT(run.converged_from, 0) << "seed " << seed;
    EXPECT_LE(run.converged_from, 10) << "seed " << seed;
  }
  EXPECT_GE(within, 9);
}

// The paper's sum of per-tree Gaussians wanders on the same input: a point on one ray scores 1
// against the source's 7, and 100 particles' weighted mean drifts along the rays. Measured on
// seeds 1–10: mean error over windows 10–30 of 0.10–0.37 m. Asserted so that nobody mistakes the
// sum for the fix: it stays above 0.1 m on most seeds.
TEST(Localizer, NoiseFreeLineOfSightWandersWithThePaperSum) {
  int wandering = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const LosRun run = RunShoeboxLos(Preset::kPaper, seed);
    std::printf("paper seed %2d: window 10 %.3f m, windows 10-30 %.3f m\n", static_cast<int>(seed),
                run.error_at_10, run.late_mean);
    wandering += run.late_mean > 0.1;
    EXPECT_LT(run.late_mean, 0.6) << "seed " << seed;  // it wanders, but near the source
  }
  EXPECT_GE(wandering, 7);
}

// One spurious direction (a noise peak towards the floor) beside the seven true ones: under the
// product it costs a bounded factor ε + g everywhere, and the estimate stays on the source.
TEST(Localizer, ProductLikelihoodToleratesASpuriousArrival) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const LosRun run =
        RunShoeboxLos(Preset::kDiffloc, seed, {{Vec3(-0.3, 0.2, -1).normalized(), 1.0}});
    EXPECT_LT(run.late_mean, 0.15) << "seed " << seed;
  }
}

// One bearing, again and again, from a static array has no range: the cloud is a line along it.
// `det` (the paper) calls that line converged because det Σ → 0 for it; `axis` does not. This
// asserts the paper's flaw, so that nobody "fixes" axis back to det.
// One bearing has no range: under `axis` its cloud stays stretched along the ray (and its
// reflection), √λ_max above 0.5 m in every window, so DESIGN's first σ_axis of 0.5 m reports
// nothing; the default σ_axis (the cut-off error's c) reports such a cloud, with its axis_m for
// the user to see. The paper's det test reports the line as a position.
TEST(Localizer, OneRepeatedBearingStaysAStretchedCloud) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const Vec3 R(3.5, 1.4, 0.6);
  const std::vector<WorldDirection> one{{Vec3(0.1, 1, 0.5).normalized(), 1.0}};
  for (const Preset preset : {Preset::kDiffloc, Preset::kPaper}) {
    LocalizerOptions options = PresetOptions(preset);
    options.tracer.N_d = 0;
    if (preset == Preset::kDiffloc) options.filter.sigma_axis = 0.5;
    Localizer localizer(mesh, options);
    int converged = 0;
    double min_axis = INFINITY;
    for (int window = 1; window <= 40; ++window) {
      const WindowEstimate e = localizer.Step(0.2 * window, R, one);
      if (window > 10) {
        converged += e.converged;
        min_axis = std::min(min_axis, e.axis_m);
      }
    }
    if (preset == Preset::kDiffloc) {
      EXPECT_EQ(converged, 0);
      EXPECT_GT(min_axis, 0.5);  // the line is long in every window
    } else {
      EXPECT_GE(converged, 25);  // det Σ is small for the line: reported as a position
    }
  }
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

// hold_s: windows without observations report the last estimate while it is at most hold_s old,
// with nothing traced and the particles left alone; then nothing. Off (0) nothing is held.
TEST(Localizer, HoldReportsTheLastEstimateThroughSilenceForHoldSeconds) {
  const ShoeboxScene scene = ShoeboxLos();
  LocalizerOptions options = PresetOptions(Preset::kDiffloc);
  options.hold_s = 0.5;
  Localizer localizer(scene.mesh, options);
  WindowEstimate last;
  for (int window = 1; window <= 15; ++window)
    last = localizer.Step(0.2 * window, scene.R, scene.directions);
  ASSERT_TRUE(last.converged);
  const auto particles = localizer.filter().particles();
  for (int window = 16; window <= 20; ++window) {
    const WindowEstimate e = localizer.Step(0.2 * window, scene.R, {});
    EXPECT_FALSE(e.has_observations);
    EXPECT_EQ(e.counts.direct + e.counts.reflection + e.counts.diffraction, 0);
    const bool within = 0.2 * (window - 15) <= 0.5 + 1e-9;  // windows 16 and 17
    EXPECT_EQ(e.converged, within) << "window " << window;
    if (within) {
      EXPECT_EQ(e.position, last.position);
      EXPECT_EQ(e.axis_m, last.axis_m);
    }
  }
  EXPECT_EQ(localizer.filter().particles(), particles);
  options.hold_s = 0;
  Localizer off(scene.mesh, options);
  for (int window = 1; window <= 15; ++window) off.Step(0.2 * window, scene.R, scene.directions);
  EXPECT_FALSE(off.Step(3.2, scene.R, {}).converged);
  options.hold_s = -1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("hold_s"), std::string::npos);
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

// The forward likelihood (DESIGN §5.6) on the shoebox's seven exact directions: the cloud settles
// on the source, the window's forward scoring stays readable after the step (last_forward), and
// Run reports every window to its observer.
TEST(Localizer, ForwardLikelihoodSettlesOnTheShoeboxSource) {
  const ShoeboxScene scene = ShoeboxLos();
  const Mesh& mesh = scene.mesh;
  const Vec3 &S = scene.S, &R = scene.R;
  const std::vector<WorldDirection>& directions = scene.directions;
  LocalizerOptions options = PresetOptions(Preset::kDiffloc);
  options.filter.likelihood = Likelihood::kForward;
  options.seed = 3;
  Localizer localizer(mesh, options);
  ASSERT_NE(localizer.forward(), nullptr);
  EXPECT_EQ(localizer.last_forward(), nullptr);
  WindowEstimate e;
  for (int window = 1; window <= 15; ++window) e = localizer.Step(0.2 * window, R, directions);
  ASSERT_TRUE(e.converged);
  std::printf("forward: %.3f m after 15 windows\n", (e.position - S).norm());
  EXPECT_LT((e.position - S).norm(), 0.15);  // measured 0.056 m (seed 3)
  const ForwardWindow* forward = localizer.last_forward();
  ASSERT_NE(forward, nullptr);
  EXPECT_GT(forward->LogLikelihood(S), forward->LogLikelihood(Vec3(4.5, 1.0, 1.2)) + 3);

  std::vector<OdasHop> hops(2);
  hops[1].time_s = 0.5;
  int calls = 0;
  const Trajectory poses({{0.0, {}}, {1.0, {}}});
  const auto estimates =
      Localizer(mesh, options).Run(hops, poses, [&](const WindowEstimate&) { ++calls; });
  EXPECT_EQ(calls, static_cast<int>(estimates.size()));
  EXPECT_EQ(calls, 3);
}

TEST(Localizer, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(LocalizerOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
