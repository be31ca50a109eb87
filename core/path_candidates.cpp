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
  const int np = static_cast<int>(polygons_.size());
  std::vector<char> faces_source(NumElements());
  for (int k = 0; k < NumElements(); ++k) faces_source[k] = Faces(ElementAt(k), source);
  for (const Unfolded& sequence : side.sequences) {
    const Element& front = sequence.elements.front();
    if (!faces_source[front.diffraction ? np + front.index : front.index]) continue;
    if (Locate(sequence, source, side.receiver, &nodes)) emit(sequence, nodes);
  }
}

namespace {

// Paths or arrivals by delay, those of equal delay in the search's order.
template <typename T>
std::vector<T> ByDelay(std::vector<T> v) {
  std::stable_sort(v.begin(), v.end(),
                   [](const T& a, const T& b) { return a.delay_s < b.delay_s; });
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

std::vector<PathArrival> PathFinder::FindArrivals(const Vec3& source,
                                                  const ReceiverSide& side) const {
  std::vector<PathArrival> arrivals;
  ForEachCandidate(source, side, [&](const Unfolded& sequence, const PathNodes& nodes) {
    if (Unoccluded(sequence, nodes)) Acoustics(sequence, nodes, &arrivals.emplace_back());
  });
  return ByDelay(std::move(arrivals));
}

std::vector<PathArrival> PathFinder::StrongestArrivals(const Vec3& source, const ReceiverSide& side,
                                                       double dynamic_range_db) const {
  struct Candidate {
    Candidate(const Unfolded* s, const PathNodes& n) : sequence(s), nodes(n) {}
    const Unfolded* sequence;
    PathNodes nodes;
    PathArrival arrival;
  };
  // Reused by the calls on one thread: a window's particles ask for thousands of candidates.
  thread_local std::vector<Candidate> candidates;
  candidates.clear();
  ForEachCandidate(source, side, [&](const Unfolded& sequence, const PathNodes& nodes) {
    Candidate& c = candidates.emplace_back(&sequence, nodes);
    Acoustics(sequence, nodes, &c.arrival);
    if (!std::isfinite(c.arrival.level_db)) candidates.pop_back();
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
  for (std::size_t i = 0; i < candidates.size(); ++i)
    rank.push_back({candidates[i].arrival.level_db, candidates[i].arrival.delay_s, i});
  std::sort(rank.begin(), rank.end());
  std::vector<PathArrival> out;
  for (const Rank& r : rank) {
    const Candidate& c = candidates[r.index];
    // The first valid candidate is the strongest; those after one out of its range are too weak.
    if (!out.empty() && c.arrival.level_db < out.front().level_db - dynamic_range_db) break;
    if (Unoccluded(*c.sequence, c.nodes)) out.push_back(c.arrival);
  }
  return out;
}

}  // namespace diffloc
