#include "core/propagation_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

// The analytic image sources of a shoebox [0, L]^3 up to `order`: index (i, j, k) mirrors
// |i| times in x, etc.; x_i = i Lx + (i even ? sx : Lx − sx).
struct LatticeImage {
  Vec3 position;
  std::array<int, 3> index;
};
std::vector<LatticeImage> ShoeboxImages(const Vec3& L, const Vec3& s, int order) {
  std::vector<LatticeImage> images;
  for (int i = -order; i <= order; ++i)
    for (int j = -order; j <= order; ++j)
      for (int k = -order; k <= order; ++k) {
        if (std::abs(i) + std::abs(j) + std::abs(k) > order) continue;
        Vec3 p;
        const int idx[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) p[a] = idx[a] * L[a] + (idx[a] % 2 == 0 ? s[a] : L[a] - s[a]);
        images.push_back({p, {i, j, k}});
      }
  return images;
}

TEST(ImageSources, ShoeboxHasExactlyTheAnalyticImagesWithExactDelaysAndGains) {
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  const Vec3 S(1.3, 3.7, 1.1), R(4.2, 1.6, 1.9);
  PathOptions options;
  options.max_diffractions = 0;
  const PathFinder finder(BuildRoomMesh(room), options);
  const auto paths = finder.Find(S, R);
  const auto images = ShoeboxImages(room.size, S, 3);
  ASSERT_EQ(images.size(), 63u);  // 1 + 6 + 18 + 38
  ASSERT_EQ(paths.size(), 63u);
  std::map<int, int> per_order;
  std::vector<char> matched(images.size(), 0);
  const BandArray wall = FindMaterial("plaster")->ReflectionFactor();
  const BandArray floor = FindMaterial("concrete")->ReflectionFactor();
  for (const PropagationPath& p : paths) {
    ++per_order[p.order];
    const Vec3 image = R + p.arrival_dir * p.length_m;
    int found = -1;
    for (std::size_t i = 0; i < images.size(); ++i)
      if (!matched[i] && (images[i].position - image).norm() < 1e-7) found = static_cast<int>(i);
    ASSERT_GE(found, 0) << p.kind << " order " << p.order << " image " << image.transpose();
    matched[found] = 1;
    const double L = (images[found].position - R).norm();
    EXPECT_NEAR(p.delay_s, L / kDefaultSpeedOfSound, 1e-9 * p.delay_s);
    EXPECT_EQ(p.order, std::abs(images[found].index[0]) + std::abs(images[found].index[1]) +
                           std::abs(images[found].index[2]));
    // Gain 1/L · Π √(1 − α): the floor (z = 0) is concrete, the rest plaster.
    for (int b = 0; b < kNumBands; ++b) {
      double expected = 1.0 / L;
      for (std::size_t e = 0; e < p.elements.size(); ++e) {
        const Vec3& q = p.points[e + 1];
        expected *= std::abs(q.z()) < 1e-9 ? floor[b] : wall[b];
      }
      EXPECT_NEAR(std::abs(p.gain[b]), expected, 1e-9 * expected);
      const double k = Wavenumber(b, kDefaultSpeedOfSound);
      EXPECT_NEAR(std::remainder(std::arg(p.gain[b]) + k * L, 2 * std::numbers::pi), 0.0, 1e-6);
    }
  }
  EXPECT_EQ(per_order[0], 1);
  EXPECT_EQ(per_order[1], 6);
  EXPECT_EQ(per_order[2], 18);
  EXPECT_EQ(per_order[3], 38);
}

// Every diffraction point sits on its edge with equal angles to the edge on both legs.
void ExpectEqualAngles(const PathFinder& finder, const PropagationPath& p) {
  for (std::size_t e = 0; e < p.elements.size(); ++e) {
    if (!p.is_diffraction[e]) continue;
    const Wedge& w = finder.wedges()[p.elements[e]];
    const Vec3& q = p.points[e + 1];
    EXPECT_LT((w.ClosestPoint(q) - q).norm(), 1e-9);
    const double in = std::acos((q - p.points[e]).normalized().dot(w.e_z));
    const double out = std::acos((p.points[e + 2] - q).normalized().dot(w.e_z));
    EXPECT_NEAR(in, out, 1e-6) << p.kind;
  }
}

TEST(Paths, PaperRoomSourceBehindTheBoxIsReachedOverTwoEdgesAndViaWallOrCeiling) {
  const PathFinder finder(BuildRoomMesh(PaperRoom()));
  const Vec3 S(3.5, 5.4, 1.2), R(3.5, 1.4, 0.6);
  const auto paths = finder.Find(S, R);
  int two_edge_left = 0, two_edge_right = 0, two_edge_top = 0, ceiling_edge = 0, edge_ceiling = 0;
  for (const PropagationPath& p : paths) {
    EXPECT_NE(p.kind, "direct");
    // No single-edge path without reflections: the box's depth blocks a leg of each.
    EXPECT_FALSE(p.diffractions == 1 && p.reflections == 0) << "single-edge path found";
    ExpectEqualAngles(finder, p);
    if (p.kind == "diffraction" && p.diffractions == 2) {
      const Vec3& q1 = p.points[1];
      const Vec3& q2 = p.points[2];
      if (std::abs(q1.x() - 2.7) < 1e-6 && std::abs(q2.x() - 2.7) < 1e-6) ++two_edge_left;
      if (std::abs(q1.x() - 4.3) < 1e-6 && std::abs(q2.x() - 4.3) < 1e-6) ++two_edge_right;
      if (std::abs(q1.z() - 2.0) < 1e-6 && std::abs(q2.z() - 2.0) < 1e-6) ++two_edge_top;
    }
    if (p.order == 2 && p.reflections == 1 && p.diffractions == 1) {
      const bool ceiling_first = std::abs(p.points[1].z() - 3.0) < 1e-9;
      const bool ceiling_last = std::abs(p.points[2].z() - 3.0) < 1e-9;
      ceiling_edge += ceiling_first && std::abs(p.points[2].z() - 2.0) < 1e-6;
      edge_ceiling += ceiling_last && std::abs(p.points[1].z() - 2.0) < 1e-6;
    }
    EXPECT_TRUE(p.arrival_dir.allFinite());
    EXPECT_NEAR(p.arrival_dir.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(two_edge_left, 1);
  EXPECT_EQ(two_edge_right, 1);
  EXPECT_EQ(two_edge_top, 1);
  EXPECT_GE(ceiling_edge, 1);
  EXPECT_GE(edge_ceiling, 1);
}

TEST(Paths, ThinScreenHasSingleEdgePathsAroundBothSidesAndOverTheTop) {
  const PathFinder finder(BuildRoomMesh(*BuiltinRoom("paper-screen")));
  const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
  int left = 0, right = 0, top = 0;
  for (const PropagationPath& p : paths) {
    EXPECT_NE(p.kind, "direct");
    ExpectEqualAngles(finder, p);
    if (p.kind != "diffraction" || p.diffractions != 1) continue;
    const Vec3& q = p.points[1];
    left += std::abs(q.x() - 2.7) < 1e-6;
    right += std::abs(q.x() - 4.3) < 1e-6;
    top += std::abs(q.z() - 2.0) < 1e-6;
  }
  EXPECT_EQ(left, 1);
  EXPECT_EQ(right, 1);
  EXPECT_EQ(top, 1);
}

TEST(Paths, LowerBandsDiffractMoreBehindTheObstacle) {
  const PathFinder finder(BuildRoomMesh(PaperRoom()));
  const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
  int checked = 0;
  for (const PropagationPath& p : paths) {
    if (p.kind != "diffraction") continue;
    // Relative to the free field over the same length, 125 Hz loses less than 4 kHz.
    const BandArray db = p.GainDb();
    EXPECT_GT(db[1], db[6]) << p.kind;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(Paths, ReciprocityOfEveryPath) {
  const PathFinder finder(BuildRoomMesh(PaperRoom()));
  const Vec3 A(3.5, 5.4, 1.2), B(3.5, 1.4, 0.6);
  const auto ab = finder.Find(A, B);
  const auto ba = finder.Find(B, A);
  ASSERT_EQ(ab.size(), ba.size());
  int diffracted = 0;
  for (const PropagationPath& p : ab) {
    // The reverse path: the same points in reverse order.
    const PropagationPath* q = nullptr;
    for (const PropagationPath& r : ba) {
      if (r.points.size() != p.points.size()) continue;
      bool same = true;
      for (std::size_t k = 0; k < p.points.size() && same; ++k)
        same = (r.points[p.points.size() - 1 - k] - p.points[k]).norm() < 1e-7;
      if (same) q = &r;
    }
    ASSERT_NE(q, nullptr) << p.kind << " has no reverse";
    diffracted += p.diffractions > 0;
    EXPECT_NEAR(p.delay_s, q->delay_s, 1e-12);
    for (int b = 0; b < kNumBands; ++b)
      EXPECT_NEAR(std::abs(p.gain[b] - q->gain[b]), 0.0, 1e-9 * std::abs(p.gain[b])) << p.kind;
  }
  EXPECT_GT(diffracted, 10);
}

}  // namespace
}  // namespace diffloc

namespace diffloc {
namespace {

// For every path of `truth`, a path of `found` of the same kind whose arrival direction lies
// within max_deg and whose delay within max_ms; returns the truth's paths that have none.
std::vector<std::string> Unmatched(const std::vector<PropagationPath>& truth,
                                   const std::vector<PropagationPath>& found, double max_deg,
                                   double max_ms) {
  std::vector<std::string> missing;
  std::vector<bool> used(found.size(), false);
  for (const PropagationPath& t : truth) {
    bool matched = false;
    for (std::size_t k = 0; k < found.size() && !matched; ++k) {
      const PropagationPath& f = found[k];
      if (used[k] || f.kind != t.kind) continue;
      const double angle = std::acos(std::clamp(f.arrival_dir.dot(t.arrival_dir), -1.0, 1.0)) *
                           180 / std::numbers::pi;
      if (angle <= max_deg && std::abs(f.delay_s - t.delay_s) * 1e3 <= max_ms)
        matched = used[k] = true;
    }
    if (!matched) missing.push_back(t.kind + " at " + std::to_string(t.delay_s * 1e3) + " ms");
  }
  return missing;
}

TEST(NoisyMeshPaths, TheReconstructedPaperRoomHasTheTrueRoomsPathsUpToOrderTwo) {
  const BoxRoom room = PaperRoom();
  PathOptions exact;
  exact.max_order = 2;
  PathOptions noisy = exact;
  noisy.surface_tolerance_m = kNoisySurfaceToleranceM;
  const PathFinder truth(BuildRoomMesh(room), exact);
  const PathFinder fitted(BuildReconstructedRoomMesh(room), noisy);
  // The true room's 11 reflectors are found again as 11 fitted regions.
  EXPECT_EQ(fitted.polygons().size(), truth.polygons().size());
  // The paper's static scene and two other source/receiver pairs around the box.
  const std::vector<std::pair<Vec3, Vec3>> pairs = {{Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6)},
                                                    {Vec3(1.2, 5.8, 1.5), Vec3(5.1, 1.1, 0.9)},
                                                    {Vec3(5.5, 4.9, 0.8), Vec3(2.0, 2.2, 1.4)}};
  for (const auto& [S, R] : pairs) {
    const auto want = truth.Find(S, R);
    const auto got = fitted.Find(S, R);
    ASSERT_GE(want.size(), 10u);
    const std::vector<std::string> missing = Unmatched(want, got, 2.0, 0.1);
    std::string list;
    for (const std::string& m : missing) list += "\n  " + m;
    EXPECT_TRUE(missing.empty()) << missing.size() << " of " << want.size()
                                 << " true paths not found on the reconstruction:" << list;
  }
}

// The forward scoring's engine (ForwardOptions' defaults) on the paper room's reconstruction.
PathOptions ForwardEngineOptions() {
  PathOptions options;
  options.max_order = 3;
  options.max_reflections = 2;
  options.max_diffractions = 1;
  options.surface_tolerance_m = kNoisySurfaceToleranceM;
  options.first_gain_band = 3;
  options.last_gain_band = 6;
  return options;
}

// StrongestArrivals gives the arrivals of Find's paths within the dynamic range of the strongest,
// and no other, strongest first, with their gains and levels over the engine's bands, though it
// ray-tests only the candidates inside the range, whether it ranks every candidate before the ray
// tests or ray-tests the diffracted ones first.
TEST(NoisyMeshPaths, StrongestArrivalsAreFindsArrivalsWithinTheRange) {
  PathOptions options = ForwardEngineOptions();
  options.fast_gains = true;
  PathOptions rays_first = options;  // every diffracted candidate ray-tested before its gains
  rays_first.rank_before_rays_max_candidates = 0;
  const Mesh mesh = BuildReconstructedRoomMesh(PaperRoom());
  for (const PathOptions& o : {options, rays_first}) {
    const PathFinder finder(mesh, o);
    const PathFinder::ReceiverSide side = finder.Prepare(Vec3(3.5, 1.4, 0.6));
    for (double range_db : {10.0, 30.0}) {
      for (const Vec3& S : {Vec3(3.1, 5.4, 1.2), Vec3(1.2, 5.8, 1.5), Vec3(5.0, 2.0, 1.0)}) {
        std::vector<PathArrival> want;
        for (const PropagationPath& p : finder.Find(S, side)) {
          EXPECT_EQ(p.gain[0], std::complex<double>(0));  // outside the engine's bands
          want.push_back({p.arrival_dir, p.delay_s, p.gain, GainLevelDb(p.gain, 3, 6)});
        }
        ASSERT_GE(want.size(), 20u);
        const std::size_t all = want.size();
        double strongest = -1e300;
        for (const PathArrival& a : want) strongest = std::max(strongest, a.level_db);
        std::erase_if(want,
                      [&](const PathArrival& a) { return a.level_db < strongest - range_db; });
        std::stable_sort(want.begin(), want.end(), [](const PathArrival& a, const PathArrival& b) {
          return a.level_db > b.level_db;
        });
        const std::vector<PathArrival> got = finder.StrongestArrivals(S, side, range_db);
        ASSERT_EQ(got.size(), want.size()) << range_db;
        EXPECT_LT(want.size(), all) << "the range must cut";
        for (std::size_t i = 0; i < got.size(); ++i) {
          EXPECT_EQ(got[i].delay_s, want[i].delay_s) << i;
          EXPECT_EQ(got[i].arrival_dir, want[i].arrival_dir) << i;
          EXPECT_EQ(got[i].gain, want[i].gain) << i;
          EXPECT_EQ(got[i].level_db, want[i].level_db) << i;
        }
      }
    }
  }
}

// The same paths in the same order: kinds, points, delays and gains to the bit.
void ExpectSamePaths(const std::vector<PropagationPath>& got,
                     const std::vector<PropagationPath>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].kind, want[i].kind) << i;
    EXPECT_EQ(got[i].points, want[i].points) << i;
    EXPECT_EQ(got[i].delay_s, want[i].delay_s) << i;
    EXPECT_EQ(got[i].gain, want[i].gain) << i;
  }
}

// Early pruning (by the receiver's side: sequences no source completes dropped, the last
// diffraction's point bounded; reflection points outside a noisy reflector's bounds) changes no
// path: the same paths, points, delays and gains as testing every sequence to the end, on exact
// and noisy meshes, with one and two diffractions; and it does drop sequences.
TEST(Paths, EarlyPruningKeepsEveryPath) {
  PathOptions exact;
  exact.max_order = 3;
  PathOptions noisy = ForwardEngineOptions();
  noisy.max_diffractions = 2;
  const std::vector<std::pair<Mesh, PathOptions>> cases = {
      {BuildRoomMesh(PaperRoom()), exact},
      {BuildReconstructedRoomMesh(PaperRoom()), noisy},
  };
  for (const auto& [mesh, options] : cases) {
    PathOptions every = options;
    every.prune_early = false;
    const PathFinder pruned(mesh, options), full(mesh, every);
    for (const Vec3& R : {Vec3(3.5, 1.4, 0.6), Vec3(1.0, 1.0, 1.6)}) {
      const PathFinder::ReceiverSide side = pruned.Prepare(R), all = full.Prepare(R);
      EXPECT_LT(side.sequences.size(), all.sequences.size());
      for (const Vec3& S : {Vec3(3.1, 5.4, 1.2), Vec3(1.2, 5.8, 1.5), Vec3(5.0, 2.0, 1.0)}) {
        SCOPED_TRACE(::testing::Message() << S.transpose() << " to " << R.transpose());
        const std::vector<PropagationPath> want = full.Find(S, all);
        ASSERT_GE(want.size(), 20u);
        ExpectSamePaths(pruned.Find(S, side), want);
      }
    }
  }
}

// max_order_two_diffractions drops exactly the paths with two diffractions above that order: the
// rest of the paths, and the double diffractions round the box's edges at order 2, stay as the
// full search finds them.
TEST(Paths, TwoDiffractionsLimitedToOrderTwo) {
  PathOptions all;
  all.max_order = 3;
  all.max_diffractions = 2;
  PathOptions limited = all;
  limited.max_order_two_diffractions = 2;
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const PathFinder full(mesh, all), short_double(mesh, limited);
  std::string why;
  limited.max_order_two_diffractions = 1;
  EXPECT_FALSE(limited.IsValid(&why));
  EXPECT_NE(why.find("max_order_two_diffractions"), std::string::npos) << why;
  const Vec3 R(3.5, 1.4, 0.6);
  int double_order_2 = 0, dropped = 0;
  for (const Vec3& S : {Vec3(3.1, 5.4, 1.2), Vec3(1.2, 5.8, 1.5)}) {
    std::vector<PropagationPath> want;
    for (PropagationPath& p : full.Find(S, R)) {
      if (p.diffractions == 2 && p.order > 2) {
        ++dropped;
        continue;
      }
      double_order_2 += p.diffractions == 2;
      want.push_back(std::move(p));
    }
    SCOPED_TRACE(::testing::Message() << S.transpose());
    ExpectSamePaths(short_double.Find(S, R), want);
  }
  EXPECT_GT(double_order_2, 0);
  EXPECT_GT(dropped, 0);
}

}  // namespace
}  // namespace diffloc
