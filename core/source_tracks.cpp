#include "core/source_tracks.h"

#include <algorithm>
#include <bit>
#include <optional>

#include "core/option_check.h"
#include "core/seed.h"

namespace diffloc {

bool TrackOptions::IsValid(std::string* error) const {
  // Named as in a parameter file.
  const OptionCheck c(error);
  return c.InRange("max_sources", max_sources, 1, 8) &&
         c.InRange("track_assign_support", assign_support, 0, 1) &&
         c.InRange("track_clear_ratio", clear_ratio, 0, 1, true) &&
         c.InRange("track_birth_trees", birth_trees, 1, 1000) &&
         c.InRange("track_present_trees", present_trees, 1, 1000) &&
         c.Positive("track_forget_s", forget_s) && c.NonNegative("track_merge_m", merge_m) &&
         c.NonNegative("track_coactive_share", coactive_share) &&
         c.InRange("track_coactive_support", coactive_support, 0, 1);
}

SourceTracks::SourceTracks(const Box3& bounds, std::shared_ptr<const RayCaster> caster,
                           const ParticleFilterOptions& filter, const TrackOptions& options,
                           std::uint64_t seed)
    : bounds_(bounds),
      caster_(std::move(caster)),
      filter_options_(filter),
      options_(options),
      seed_(seed) {}

std::vector<double> SourceTracks::Support(const ParticleFilter& filter,
                                          const std::vector<RayPathTree>& trees) {
  const std::vector<Vec3>& particles = filter.particles();
  if (particles.empty()) return std::vector<double>(trees.size(), 0.0);
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : particles) mean += x;
  return filter.TreeScores(mean / static_cast<double>(particles.size()), trees);
}

std::vector<int> SourceTracks::ids() const {
  std::vector<int> out;
  for (const Track& track : tracks_) out.push_back(track.id);
  return out;
}

std::vector<Vec3> SourceTracks::particles() const {
  std::vector<Vec3> out;
  for (const Track& track : tracks_)
    out.insert(out.end(), track.filter->particles().begin(), track.filter->particles().end());
  return out;
}

SourceTracks::Track& SourceTracks::Birth(double t) {
  const int id = next_id_++;
  // Track 0 draws the one-filter localizer's stream; the others their own.
  const std::uint64_t seed = id == 0 ? seed_ : MixSeed(seed_ ^ (0x9e3779b97f4a7c15ULL * id));
  Track track;
  track.id = id;
  track.filter = std::make_unique<ParticleFilter>(bounds_, caster_, filter_options_, seed);
  track.last_t = t;
  tracks_.push_back(std::move(track));
  return tracks_.back();
}

namespace {

// The trees listed in `members` and the arrivals of `bursts` that lie on them, re-indexed.
void Subset(const std::vector<RayPathTree>& trees, const std::vector<BurstDelays>& bursts,
            const std::vector<int>& members, std::vector<RayPathTree>* sub_trees,
            std::vector<BurstDelays>* sub_bursts) {
  std::vector<int> index(trees.size(), -1);
  sub_trees->clear();
  for (int n : members) {
    index[n] = static_cast<int>(sub_trees->size());
    sub_trees->push_back(trees[n]);
  }
  sub_bursts->clear();
  for (const BurstDelays& b : bursts) {
    BurstDelays kept;
    for (const BurstDelays::Arrival& a : b.arrivals)
      if (a.tree >= 0 && a.tree < static_cast<int>(index.size()) && index[a.tree] >= 0)
        kept.arrivals.push_back({index[a.tree], a.tau_s});
    if (!kept.arrivals.empty()) sub_bursts->push_back(std::move(kept));
  }
}

}  // namespace

std::vector<TrackEstimate> SourceTracks::Update(double t, const std::vector<RayPathTree>& trees,
                                                const Vec3& array,
                                                const std::vector<BurstDelays>& bursts,
                                                const std::vector<std::uint64_t>& hops,
                                                const ForwardFor& forward) {
  // Assignment: each tree to the track that explains it best, if well enough.
  const std::size_t J = tracks_.size();
  std::vector<std::vector<double>> support(J);
  for (std::size_t j = 0; j < J; ++j) support[j] = Support(*tracks_[j].filter, trees);
  const auto best_of = [&](std::size_t n, const std::vector<bool>& present) {
    int owner = -1;
    double best = 0;
    for (std::size_t j = 0; j < J; ++j)
      if (present[j] && support[j][n] >= options_.assign_support && support[j][n] > best) {
        best = support[j][n];
        owner = static_cast<int>(j);
      }
    return owner;
  };
  // With several tracks, a track is present in this window when at least birth_trees of the
  // trees it explains best, it explains clearly: every other track's support for them is below
  // clear_ratio times its own. The trees of an absent track go to the best present track that
  // explains them, or to none (they start nothing: a track explains them).
  std::vector<bool> present(J, true);
  if (J > 1) {
    std::vector<int> clear(J, 0);
    for (std::size_t n = 0; n < trees.size(); ++n) {
      const int owner = best_of(n, present);
      if (owner < 0) continue;
      bool alone = true;
      for (std::size_t j = 0; j < J; ++j)
        if (static_cast<int>(j) != owner &&
            support[j][n] >= options_.clear_ratio * support[owner][n])
          alone = false;
      clear[owner] += alone;
    }
    for (std::size_t j = 0; j < J; ++j) present[j] = clear[j] >= options_.present_trees;
  }
  std::vector<std::vector<int>> members(J);
  std::vector<int> unexplained;
  const std::vector<bool> all(J, true);
  for (std::size_t n = 0; n < trees.size(); ++n) {
    const int owner = best_of(n, present);
    if (owner >= 0) {
      members[owner].push_back(static_cast<int>(n));
    } else if (best_of(n, all) < 0) {
      unexplained.push_back(static_cast<int>(n));
    }
  }

  struct Updated {
    std::size_t track;
    TrackEstimate estimate;
  };
  std::vector<Updated> updated;
  std::vector<RayPathTree> sub_trees;
  std::vector<BurstDelays> sub_bursts;
  const auto update = [&](std::size_t j, const std::vector<int>& own) {
    Subset(trees, bursts, own, &sub_trees, &sub_bursts);
    Track& track = tracks_[j];
    std::optional<ForwardWindow> window;
    if (forward) window.emplace(forward(sub_trees, sub_bursts));
    track.last = track.filter->Update(sub_trees, array, sub_bursts, window ? &*window : nullptr);
    track.last_t = t;
    updated.push_back({j, {track.id, static_cast<int>(own.size()), track.last}});
  };
  for (std::size_t j = 0; j < members.size(); ++j)
    if (!members[j].empty()) update(j, members[j]);
  // Birth: the first window's trees, or enough unexplained ones while a place is free and they
  // do not sound with a track (TrackOptions::coactive_share).
  const bool first = tracks_.empty();
  bool coactive = false;
  if (!first && options_.coactive_share <= 1 && hops.size() == trees.size()) {
    std::uint64_t heard = 0;
    for (int n : unexplained) heard |= hops[n];
    const int count = std::popcount(heard);
    for (std::size_t j = 0; j < J && count > 0; ++j) {
      std::uint64_t own = 0;  // the hops of the trees j explains well
      for (int n : members[j])
        if (support[j][n] >= options_.coactive_support) own |= hops[n];
      coactive |= std::popcount(heard & own) >= options_.coactive_share * count;
    }
  }
  if (!unexplained.empty() && size() < options_.max_sources && !coactive &&
      (first || static_cast<int>(unexplained.size()) >= options_.birth_trees)) {
    Birth(t);
    update(tracks_.size() - 1, unexplained);
  }
  // Merging: two converged tracks on one place are one; the younger goes.
  std::vector<bool> gone(tracks_.size(), false);
  for (const Updated& a : updated)
    for (const Updated& b : updated) {
      if (a.estimate.id >= b.estimate.id || gone[a.track] || gone[b.track]) continue;
      if (!a.estimate.estimate.converged || !b.estimate.estimate.converged) continue;
      if ((a.estimate.estimate.mean - b.estimate.estimate.mean).norm() < options_.merge_m)
        gone[b.track] = true;
    }
  // Forgetting: no tree for forget_s.
  for (std::size_t j = 0; j < tracks_.size(); ++j)
    gone[j] = gone[j] || t - tracks_[j].last_t > options_.forget_s;
  std::vector<TrackEstimate> out;
  for (const Updated& u : updated)
    if (!gone[u.track]) out.push_back(u.estimate);
  std::vector<Track> kept;
  for (std::size_t j = 0; j < tracks_.size(); ++j)
    if (!gone[j]) kept.push_back(std::move(tracks_[j]));
  tracks_ = std::move(kept);
  std::sort(out.begin(), out.end(),
            [](const TrackEstimate& a, const TrackEstimate& b) { return a.id < b.id; });
  return out;
}

}  // namespace diffloc
