// diffloc: several sources at once (issue 28) — one particle filter per source hypothesis, each
// window's ray-path trees assigned to the hypothesis whose particles explain them, with birth,
// merging and forgetting, as ODAS's tracker keeps a set of directions (Grondin & Michaud 2019);
// here each track is a position.
//
// The paper's filter (DESIGN §5.2) assumes one source: under the product likelihood every tree
// must be explained by one point, so two sources pull one cloud between them or leave one
// unexplained. Here a tree n joins track j when the support S_jn = g_n(x̄_j), the tree's score at
// the mean of j's particles, is the largest over the tracks and at least `assign_support`;
// each track is updated with its own trees only (and the delays of its own bursts); the trees
// no track explains start a new track when there are at least `birth_trees` of them — a lone
// spurious direction is one tree, a real source brings its direct path and its reflections or
// edges. With several tracks, a track takes part in a window only when enough of its trees are
// clearly its own (TrackOptions::clear_ratio); the others' trees then go to the tracks present.
// The first window's trees all start the first track: with one source this is the one-filter
// localizer. Under the forward likelihoods (DESIGN §5.6) each track's particles must explain its
// own trees' arrivals, while a strong arrival they predict counts as heard when any tree of the
// window matches it (ForwardWindow's `heard`).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/particle_filter.h"

namespace diffloc {

struct TrackOptions {
  int max_sources = 1;          // tracks at once; 1 is the paper's single filter (no tracking)
  double assign_support = 0.1;  // the least support S_jn for tree n to join track j
  int birth_trees = 6;          // unexplained trees that start a new track
  int present_trees = 6;        // clearly own trees that make a track present (below)
  // With several tracks, track j is present in a window (updated, reported) when at least
  // present_trees of the trees it explains best have every other track's support below
  // clear_ratio · S_jn. Measured on the three two-source built-ins (docs/decisions/
  // 2026-12-20-several-sources.md): without the test a track that lives on another source's
  // leftover trees is reported where its source is silent.
  double clear_ratio = 0.5;
  double forget_s = 5.0;  // a track that got no tree this long is forgotten, s
  double merge_m = 0.5;   // two converged tracks whose means are closer are one, m
  // Birth waits while the unexplained trees sound with a track: when at least coactive_share of
  // the hops they were heard in also hold a tree that a present track explains with support at
  // least coactive_support, they are taken to be that track's source heard another way (one
  // talker's paths round two edges sound in the same hops; two talkers each in their own spurts).
  // Off above 1, the default: measured in docs/decisions/2026-12-20-several-sources.md, it keeps
  // one source from splitting into two tracks where max_sources exceeds the sources, at a cost to
  // two sources that sound at the same time.
  double coactive_share = 2.0;
  double coactive_support = 0.3;

  bool IsValid(std::string* error) const;
};

// A track's state after a window in which it got trees.
struct TrackEstimate {
  int id = 0;     // stable for the track's life; ids count up from 0 and are never reused
  int trees = 0;  // trees assigned to it this window
  FilterEstimate estimate;
};

class SourceTracks {
 public:
  // As ParticleFilter's constructor; track k's filter is seeded from `seed` and k (track 0 with
  // `seed` itself).
  SourceTracks(const Box3& bounds, std::shared_ptr<const RayCaster> caster,
               const ParticleFilterOptions& filter, const TrackOptions& options,
               std::uint64_t seed);

  // One window at time t with trees (not empty): assignment, the tracks' updates, birth from
  // the unexplained trees, merging, forgetting. Returns the tracks that got trees this window,
  // by id. `bursts` index `trees`; each track gets the arrivals on its own trees.
  // `hops` (empty, or one per tree): the hops of the window each tree was heard in, a bit each.
  // Under the forward likelihoods `forward` gives each track its forward window from the trees
  // and bursts it was assigned (re-indexed as the track sees them): each track's particles are
  // asked to explain their own source's arrivals only.
  using ForwardFor = std::function<ForwardWindow(const std::vector<RayPathTree>& trees,
                                                 const std::vector<BurstDelays>& bursts)>;
  std::vector<TrackEstimate> Update(double t, const std::vector<RayPathTree>& trees,
                                    const Vec3& array, const std::vector<BurstDelays>& bursts,
                                    const std::vector<std::uint64_t>& hops = {},
                                    const ForwardFor& forward = {});

  // S_jn of every tree for the particles of `filter`: g_n at their mean (0 before the first
  // draw). Measured on the two-source shoebox (issue 28), the mean of g_n over the particles
  // instead favours the tighter cloud and gives a ray passing near both sources to the wrong
  // one.
  static std::vector<double> Support(const ParticleFilter& filter,
                                     const std::vector<RayPathTree>& trees);

  int size() const { return static_cast<int>(tracks_.size()); }
  // The ids of the tracks held now, in birth order.
  std::vector<int> ids() const;
  // Every track's particles, in the order of ids().
  std::vector<Vec3> particles() const;

 private:
  struct Track {
    int id = 0;
    std::unique_ptr<ParticleFilter> filter;
    double last_t = 0;  // the last window in which it got trees
    FilterEstimate last;
  };
  Track& Birth(double t);

  Box3 bounds_;
  std::shared_ptr<const RayCaster> caster_;
  ParticleFilterOptions filter_options_;
  TrackOptions options_;
  std::uint64_t seed_;
  int next_id_ = 0;
  std::vector<Track> tracks_;
};

}  // namespace diffloc
