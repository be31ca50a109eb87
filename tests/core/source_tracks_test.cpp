// Several sources at once (core/source_tracks, issue 28): in a shoebox with exact observations
// (each source's direct path and its reflections up to order 2, every window) two sources give
// two tracks, each on its source, with stable ids; a source that stops loses its track's reports
// within 1 s, one that starts gets a track within 1 s; max_sources 1 is the one-filter localizer.
#include "core/source_tracks.h"

#include <gtest/gtest.h>

#include <map>

#include "core/localizer.h"
#include "core/propagation_paths.h"
#include "scenarios/localizer_preset.h"
#include "scenarios/room_builder.h"

namespace diffloc {
namespace {

struct TwoSourceShoebox {
  Mesh mesh;
  Vec3 R{3.0, 1.0, 0.8};
  Vec3 A{1.2, 3.8, 1.4}, B{4.8, 3.6, 1.1};
  std::vector<WorldDirection> a, b;  // exact directions of each source's order ≤ 1 paths
};

TwoSourceShoebox MakeShoebox() {
  TwoSourceShoebox s;
  s.mesh = BuildRoomMesh(BoxRoom{.size = Vec3(6, 5, 3)});
  PathOptions options;
  options.max_order = 2;
  const PathFinder finder(s.mesh, options);
  for (const PropagationPath& p : finder.Find(s.A, s.R)) s.a.push_back({p.arrival_dir, 1.0});
  for (const PropagationPath& p : finder.Find(s.B, s.R)) s.b.push_back({p.arrival_dir, 1.0});
  EXPECT_EQ(s.a.size(), 25u);  // 1 + 6 + 18 in a shoebox
  EXPECT_EQ(s.b.size(), 25u);
  return s;
}

LocalizerOptions TwoTracks(std::uint64_t seed) {
  LocalizerOptions options = PresetOptions(Preset::kDiffloc);
  options.seed = seed;
  options.tracks.max_sources = 2;
  return options;
}

std::vector<WorldDirection> Both(const TwoSourceShoebox& s) {
  std::vector<WorldDirection> d = s.a;
  d.insert(d.end(), s.b.begin(), s.b.end());
  return d;
}

// Each track on its source: the mean error over windows 20–30 under 0.1 m (the one-source
// shoebox test's bound) and no window beyond 0.15 m; under the product likelihood and under
// hybrid, where each track scores its own trees forward.
void ExpectTwoTracksOnTheirSources(Likelihood likelihood) {
  const TwoSourceShoebox s = MakeShoebox();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    LocalizerOptions options = TwoTracks(seed);
    options.filter.likelihood = likelihood;
    Localizer localizer(s.mesh, options);
    std::map<int, int> windows_of;  // id → windows 20–30 in which it was reported
    double sum_a = 0, sum_b = 0;
    for (int w = 1; w <= 30; ++w) {
      const std::vector<WindowEstimate> rows = localizer.StepSources(0.2 * w, s.R, Both(s));
      if (w < 20) continue;
      // From window 20 on: exactly two reported tracks, one on each source.
      ASSERT_EQ(rows.size(), 2u) << "seed " << seed << " window " << w;
      ASSERT_TRUE(rows[0].converged && rows[1].converged) << "seed " << seed << " window " << w;
      const bool first_on_a = (rows[0].position - s.A).norm() < (rows[1].position - s.A).norm();
      const double to_a = (rows[first_on_a ? 0 : 1].position - s.A).norm();
      const double to_b = (rows[first_on_a ? 1 : 0].position - s.B).norm();
      EXPECT_LT(to_a, 0.15) << "seed " << seed << " window " << w;
      EXPECT_LT(to_b, 0.15) << "seed " << seed << " window " << w;
      sum_a += to_a / 11;
      sum_b += to_b / 11;
      for (const WindowEstimate& e : rows) ++windows_of[e.source_id];
    }
    EXPECT_LT(sum_a, 0.1) << "seed " << seed;
    EXPECT_LT(sum_b, 0.1) << "seed " << seed;
    // The same two ids in every window from 20 to 30.
    ASSERT_EQ(windows_of.size(), 2u) << "seed " << seed;
    for (const auto& [id, n] : windows_of) EXPECT_EQ(n, 11) << "seed " << seed << " id " << id;
  }
}

TEST(SourceTracks, TwoSourcesGiveTwoTracksEachOnItsSourceWithStableIds) {
  ExpectTwoTracksOnTheirSources(Likelihood::kProduct);
}

TEST(SourceTracks, TwoSourcesGiveTwoTracksUnderTheHybridLikelihoodToo) {
  ExpectTwoTracksOnTheirSources(Likelihood::kHybrid);
}

TEST(SourceTracks, AStoppingSourceLosesItsTrackAndAStartingOneGetsOneWithinASecond) {
  const TwoSourceShoebox s = MakeShoebox();
  const double W = 0.2;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Localizer localizer(s.mesh, TwoTracks(seed));
    // 0–6 s: A alone; 6–12 s: A and B; 12–18 s: B alone.
    int a_id = -1, b_id = -1;
    double b_born = -1, a_last = -1;
    for (int w = 0; w < 90; ++w) {
      const double t = W * (w + 0.5);
      std::vector<WorldDirection> heard;
      if (t < 12) heard.insert(heard.end(), s.a.begin(), s.a.end());
      if (t >= 6) heard.insert(heard.end(), s.b.begin(), s.b.end());
      for (const WindowEstimate& e : localizer.StepSources(t, s.R, heard)) {
        if (!e.converged) continue;
        if ((e.position - s.A).norm() < 0.3) {
          if (a_id < 0) a_id = e.source_id;
          EXPECT_EQ(e.source_id, a_id) << "seed " << seed << " at " << t << " s";
          a_last = t;
        }
        if ((e.position - s.B).norm() < 0.3) {
          if (b_id < 0) {
            b_id = e.source_id;
            b_born = t;
          }
          EXPECT_EQ(e.source_id, b_id) << "seed " << seed << " at " << t << " s";
        }
      }
    }
    ASSERT_GE(a_id, 0);
    ASSERT_GE(b_id, 0);
    EXPECT_NE(a_id, b_id);
    EXPECT_GT(b_born, 6.0);
    EXPECT_LE(b_born, 7.0) << "seed " << seed;  // born within 1 s of B's start
    EXPECT_GE(a_last, 11.0);
    EXPECT_LE(a_last, 13.0) << "seed " << seed;  // no longer reported 1 s after A stops
  }
}

// The co-activity test (TrackOptions::coactive_share): A sounds alone for a second, then B joins.
// When every hop holds both, B's trees sound with A's track and start nothing; when each sounds in
// its own hops, B gets a track as it does without the test.
TEST(SourceTracks, TreesHeardInATracksHopsStartNoTrack) {
  const TwoSourceShoebox s = MakeShoebox();
  const auto in_hops = [](std::vector<WorldDirection> d, int first, int count) {
    for (std::size_t i = 0; i < d.size(); ++i) d[i].hop = first + static_cast<int>(i) % count;
    return d;
  };
  for (const bool apart : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      LocalizerOptions options = TwoTracks(seed);
      options.tracks.coactive_share = 0.7;
      Localizer localizer(s.mesh, options);
      std::map<int, int> windows_of;  // id → windows in which it was reported
      for (int w = 1; w <= 20; ++w) {
        std::vector<WorldDirection> d = in_hops(s.a, 0, apart ? 12 : 25);
        if (w > 5)
          for (const WorldDirection& b : in_hops(s.b, apart ? 12 : 0, apart ? 13 : 25))
            d.push_back(b);
        for (const WindowEstimate& e : localizer.StepSources(0.2 * w, s.R, d))
          if (e.converged) ++windows_of[e.source_id];
      }
      EXPECT_EQ(windows_of.size(), apart ? 2u : 1u) << "apart " << apart << " seed " << seed;
    }
  }
}

TEST(SourceTracks, OneSourceAllowedIsTheOneFilterLocalizer) {
  const TwoSourceShoebox s = MakeShoebox();
  LocalizerOptions one = PresetOptions(Preset::kDiffloc);
  one.seed = 3;
  Localizer plain(s.mesh, one);
  Localizer through_rows(s.mesh, one);
  for (int w = 1; w <= 10; ++w) {
    const WindowEstimate e = plain.Step(0.2 * w, s.R, s.a);
    const std::vector<WindowEstimate> rows = through_rows.StepSources(0.2 * w, s.R, s.a);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].source_id, 0);
    EXPECT_EQ(rows[0].position, e.position);
    EXPECT_EQ(rows[0].converged, e.converged);
  }
}

TEST(SourceTracks, OptionsAreCheckedByName) {
  LocalizerOptions o = PresetOptions(Preset::kDiffloc);
  std::string why;
  o.tracks.max_sources = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_sources"), std::string::npos) << why;
  o.tracks.max_sources = 2;
  o.tracks.forget_s = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("track_forget_s"), std::string::npos) << why;
  o.tracks.forget_s = 5;
  o.filter.likelihood = Likelihood::kHybrid;  // each track scores its own arrivals forward
  EXPECT_TRUE(o.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
