// diffloc: every propagation path between a source and a receiver in the true room — direct,
// specular reflections (image sources) and UTD edge diffraction, combined (DESIGN §6.1–6.2).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/ray_caster.h"
#include "core/wedge.h"
#include "core/bands.h"
#include "core/materials.h"
#include "core/planar_polygons.h"

namespace diffloc {

struct PathOptions {
  int max_order = 3;         // K: reflections + diffractions per path
  int max_diffractions = 2;  // diffractions per path (two are needed behind a deep obstacle)
  double speed_of_sound = kDefaultSpeedOfSound;
  PlanarPolygonOptions polygons;
  WedgeOptions wedges;
  // Legs that start or end on an edge are tested for occlusion this far off the edge, along the
  // bisector of its faces, so that a leg along a face shared by two wedges is not blocked by it.
  double edge_offset_m = 1e-3;

  bool IsValid(std::string* error) const;
};

// One propagation path from source to receiver.
struct PropagationPath {
  // "direct", "reflection", "diffraction", or the element kinds in order with repeats folded,
  // e.g. "reflection-diffraction", "diffraction-reflection-diffraction".
  std::string kind;
  int order = 0;  // reflections + diffractions
  int reflections = 0;
  int diffractions = 0;
  std::vector<Vec3> points;          // source, every reflection/diffraction point, receiver
  std::vector<int> elements;         // per inner point: polygon index (reflection) or wedge index
  std::vector<bool> is_diffraction;  // per inner point
  double length_m = 0;               // unfolded length
  double delay_s = 0;
  Vec3 arrival_dir = Vec3::Zero();  // unit, from the receiver towards where the sound comes from
  BandComplex gain{};               // complex pressure at the receiver for a unit point source

  BandArray GainDb() const;  // 20 log10 |gain| per band
};

// Gains follow DESIGN §6.2. For two diffractions the spreading is DESIGN's chain with the
// accumulated distance; each coefficient's distance parameter L uses the distances to its
// neighbouring nodes, which keeps the chain reciprocal (source ↔ receiver gives the same value).
//
// Finds paths in one fixed room. Construction extracts polygons and wedges and builds the ray
// caster; Find is const and can be called for many source/receiver pairs.
class PathFinder {
 public:
  // The largest search accepted: Σ_k (reflectors + wedges)^k for k ≤ max_order (the paper room
  // needs 7 × 10³, the cluttered room 2 × 10⁵).
  static constexpr double kMaxPathSequences = 5e6;

  // Throws InputError when a triangle's material is not in the material table, for invalid
  // options, or when the search would exceed kMaxPathSequences.
  PathFinder(const Mesh& mesh, const PathOptions& options = {});

  // All valid paths, sorted by delay. A source or receiver outside the air is the caller's
  // business (scenario validation rejects it).
  std::vector<PropagationPath> Find(const Vec3& source, const Vec3& receiver) const;

  const Mesh& mesh() const { return mesh_; }
  const std::vector<PlanarPolygon>& polygons() const { return polygons_; }
  const std::vector<Wedge>& wedges() const { return wedges_; }
  const PathOptions& options() const { return options_; }
  // Two-edge paths dropped so far because the equal-angle iteration did not converge while its
  // last iterate lay on both edges (such an iterate is never kept). Counted across Find calls.
  std::size_t unconverged_paths() const { return unconverged_; }

 private:
  struct Element {
    bool diffraction;
    int index;
  };
  void Enumerate(std::vector<Element>* sequence, int diffractions, const Vec3& source,
                 const Vec3& receiver, std::vector<PropagationPath>* out) const;
  bool Evaluate(const std::vector<Element>& sequence, const Vec3& source, const Vec3& receiver,
                PropagationPath* path) const;

  Mesh mesh_;
  PathOptions options_;
  std::vector<PlanarPolygon> polygons_;
  std::vector<BandArray> polygon_reflection_;  // √(1 − α_b) per polygon
  std::vector<Wedge> wedges_;
  std::unique_ptr<RayCaster> caster_;
  mutable std::atomic<std::size_t> unconverged_{0};
};

}  // namespace diffloc
