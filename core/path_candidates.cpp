// The path search run (DESIGN §6.1): every prepared sequence located for each source, the
// candidates' legs tested, and what the callers keep — paths, arrivals, or the strongest arrivals.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/propagation_paths.h"  // PathFinder: the search is part of it

namespace diffloc {

std::vector<PropagationPath> PathFinder::Find(const Vec3& source, const Vec3& receiver) const {
  return Find(source, Prepare(receiver));
}

template <typename Emit>
void PathFinder::ForEachCandidate(const Vec3& source, const ReceiverSide& side, Emit&& emit) const {
  PathNodes nodes;
  if (Locate(side.direct, source, side.receiver, &nodes)) emit(side.direct, nodes);
  // Whether the source faces each element, tested once: the first check of every sequence.
  thread_local std::vector<char> faces_source;  // reused: called for every particle
  faces_source.resize(NumElements());
  for (int k = 0; k < NumElements(); ++k) faces_source[k] = Faces(ElementAt(k), source);
  for (std::size_t i = 0; i < side.sequences.size(); ++i) {
    const ReceiverSide::Screen& screen = side.screens[i];
    if (!faces_source[screen.first_element]) continue;
    const Unfolded& sequence = side.sequences[i];
    if (screen.one_edge) {
      // DiffractionPoints' closed form and its tests, on the packed copy of the edge.
      const double t =
          EqualAngleParameter(screen.edge.a, screen.edge.e, source, screen.receiver_about_edge);
      if (!(t >= screen.t_min && t <= screen.t_max)) continue;
      if (LocateWithEdgeAt(sequence, t, source, side.receiver, &nodes)) emit(sequence, nodes);
    } else if (Locate(sequence, source, side.receiver, &nodes)) {
      emit(sequence, nodes);
    }
  }
}

namespace {

// Paths by delay, those of equal delay in the search's order.
std::vector<PropagationPath> ByDelay(std::vector<PropagationPath> v) {
  std::stable_sort(v.begin(), v.end(), [](const PropagationPath& a, const PropagationPath& b) {
    return a.delay_s < b.delay_s;
  });
  return v;
}

}  // namespace

std::vector<PropagationPath> PathFinder::Find(const Vec3& source, const ReceiverSide& side) const {
  std::vector<PropagationPath> paths;
  ForEachCandidate(source, side, [&](const Unfolded& sequence, const PathNodes& nodes) {
    if (Unoccluded(sequence, nodes)) Gains(sequence, nodes, &paths.emplace_back());
  });
  return ByDelay(std::move(paths));
}

std::vector<PathArrival> PathFinder::StrongestArrivals(const Vec3& source, const ReceiverSide& side,
                                                       double dynamic_range_db) const {
  struct Candidate {
    Candidate(const Unfolded* s, const PathNodes& n) : sequence(s), nodes(n) {}
    const Unfolded* sequence;
    PathNodes nodes;
    PathArrival arrival;
    bool tested = false;  // its legs are known to be unoccluded
  };
  // Reused by the calls on one thread: a window's particles ask for thousands of candidates.
  thread_local std::vector<Candidate> candidates;
  candidates.clear();
  // Every level first (a room: most candidates are valid, and those out of the range need no ray
  // test); once a source has more candidates than rank_before_rays_max_candidates (a scan: most
  // are occluded), the diffracted ones' legs before their UTD gains. The same arrivals either way.
  bool rays_first = false;
  auto drop_occluded = [&](std::size_t from) {  // diffracted candidates from `from` on
    std::size_t kept = from;
    for (std::size_t i = from; i < candidates.size(); ++i) {
      Candidate& c = candidates[i];
      if (!c.sequence->edges.empty() && !c.tested) {
        if (!Unoccluded(*c.sequence, c.nodes)) continue;
        c.tested = true;
      }
      if (kept != i) candidates[kept] = c;
      ++kept;
    }
    candidates.resize(kept, Candidate(nullptr, {}));
  };
  ForEachCandidate(source, side, [&](const Unfolded& sequence, const PathNodes& nodes) {
    if (!rays_first &&
        candidates.size() >= static_cast<std::size_t>(options_.rank_before_rays_max_candidates)) {
      rays_first = true;
      drop_occluded(0);
    }
    candidates.emplace_back(&sequence, nodes);
    if (rays_first) drop_occluded(candidates.size() - 1);
  });
  // Strongest first, equal levels by delay, then in the search's order.
  struct Rank {
    double level_db, delay_s;
    std::size_t index;
    bool operator<(const Rank& o) const {
      if (level_db != o.level_db) return level_db > o.level_db;
      if (delay_s != o.delay_s) return delay_s < o.delay_s;
      return index < o.index;
    }
  };
  thread_local std::vector<Rank> rank;
  rank.clear();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    PathArrival& a = candidates[i].arrival;
    Acoustics(*candidates[i].sequence, candidates[i].nodes, &a);
    if (std::isfinite(a.level_db)) rank.push_back({a.level_db, a.delay_s, i});
  }
  std::sort(rank.begin(), rank.end());
  std::vector<PathArrival> out;
  for (const Rank& r : rank) {
    const Candidate& c = candidates[r.index];
    // The first valid candidate is the strongest; those after one out of its range are too weak.
    if (!out.empty() && c.arrival.level_db < out.front().level_db - dynamic_range_db) break;
    if (c.tested || Unoccluded(*c.sequence, c.nodes)) out.push_back(c.arrival);
  }
  // A scan's buffer (tens of MB) is not kept for the thread's life.
  constexpr std::size_t kKeptCandidates = 1 << 14;
  if (candidates.capacity() > kKeptCandidates) candidates = {};
  return out;
}

}  // namespace diffloc
