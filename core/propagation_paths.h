// diffloc: every propagation path between a source and a receiver in the true room — direct,
// specular reflections (image sources) and UTD edge diffraction, combined (DESIGN §6.1–6.2).
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/bands.h"
#include "core/edge_points.h"
#include "core/materials.h"
#include "core/mesh.h"
#include "core/planar_polygons.h"
#include "core/ray_caster.h"
#include "core/utd.h"
#include "core/wedge.h"

namespace diffloc {

// The surface tolerance for a noisy mesh (a reconstruction's 1 cm jitter is 3σ inside it).
inline constexpr double kNoisySurfaceToleranceM = 0.03;

struct PathOptions {
  static constexpr int kMaxOrder = 6;
  int max_order = 3;         // K: reflections + diffractions per path, at most kMaxOrder
  int max_diffractions = 2;  // diffractions per path (two are needed behind a deep obstacle)
  int max_reflections = 6;   // reflections per path (the order bounds them first)
  // A path with two diffractions has at most this order (a double diffraction round an obstacle
  // at 2, with one reflection at 3). Above max_order: max_order bounds it alone.
  int max_order_two_diffractions = kMaxOrder;
  double speed_of_sound = kDefaultSpeedOfSound;
  PlanarPolygonOptions polygons;
  WedgeOptions wedges;
  // Legs that start or end on an edge are tested for occlusion this far off the edge, along the
  // bisector of its faces, so that a leg along a face shared by two wedges is not blocked by it.
  double edge_offset_m = 1e-3;
  // 0: the mesh's planes are exact (the simulator's true room). > 0: a noisy mesh (the
  // localizer's reconstruction, a scan): reflectors are fitted planar regions (FitPlanarRegions
  // with fit_angle_deg and this offset tolerance), and a leg that ends on a reflector must reach
  // one of that reflector's triangles within this distance of the fitted plane; points on
  // reflectors (edges: twice) are lifted this far into the air before their legs are tested.
  double surface_tolerance_m = 0;
  double fit_angle_deg = 10;  // a noisy mesh's triangles join a region within this angle
  // Gains are computed in the bands first_gain_band..last_gain_band only (others stay 0), with
  // the tabulated UTD transition function and without the legs' propagation phases when
  // `fast_gains`: the forward scoring's levels (|gain| is all it reads). The simulator computes
  // every band exactly, with its phase.
  int first_gain_band = 0, last_gain_band = kNumBands - 1;
  bool fast_gains = false;
  // StrongestArrivals computes every candidate's level before its ray tests while a source has
  // at most this many candidates (a room: most are valid, and those out of the range are never
  // ray-tested); beyond (a scan, where most are occluded) it ray-tests the diffracted ones before
  // their UTD gains. The same arrivals either way: only the time differs.
  int rank_before_rays_max_candidates = 4096;
  // Prepare drops the sequences that no source can complete, and bounds the last diffraction's
  // point, by the receiver's side alone (ReceiverSideRange); on a noisy mesh a reflection point
  // outside its reflector's bounds is rejected before its gains, not by the leg's ray test. The
  // same paths, fewer tests. False tests every sequence to the end (what pruning is checked by).
  bool prune_early = true;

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

// What a listener needs of a path, without its points and elements: the forward scoring's
// predictions (core/forward_scoring.h) ask for thousands per window.
struct PathArrival {
  Vec3 arrival_dir = Vec3::Zero();  // as PropagationPath's
  double delay_s = 0;
  BandComplex gain{};
  double level_db = 0;  // GainLevelDb over the bands the engine computes
};

// 10 log10 Σ_b |gain_b|² over bands first..last (a floor of 10^-300 in energy), dB.
double GainLevelDb(const BandComplex& gain, int first, int last);

// Gains follow DESIGN §6.2. For two diffractions the spreading is DESIGN's chain with the
// accumulated distance; each coefficient's distance parameter L uses the distances to its
// neighbouring nodes, which keeps the chain reciprocal (source ↔ receiver gives the same value).
//
// Finds paths in one fixed room. Construction extracts polygons and wedges and builds the ray
// caster; Find is const and can be called for many source/receiver pairs.
class PathFinder {
 public:
  // One reflector (index into polygons()) or edge (index into wedges()) of a path.
  struct Element {
    bool diffraction;
    int index;
    auto operator<=>(const Element&) const = default;
  };

  // The largest search accepted: Σ_k (reflectors + wedges)^k for k ≤ max_order (the paper room
  // needs 7 × 10³, the cluttered room 2 × 10⁵).
  static constexpr double kMaxPathSequences = 5e6;

  // Throws InputError when a triangle's material is not in the material table, for invalid
  // options, or when the search would exceed kMaxPathSequences.
  PathFinder(const Mesh& mesh, const PathOptions& options = {});

  // All valid paths, sorted by delay. A source or receiver outside the air is the caller's
  // business (scenario validation rejects it).
  std::vector<PropagationPath> Find(const Vec3& source, const Vec3& receiver) const;

  // An isometry x ↦ A x + b (a composition of mirrors).
  struct Isometry {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    Vec3 b = Vec3::Zero();
    Vec3 operator()(const Vec3& x) const { return A * x + b; }
    Vec3 Inverse(const Vec3& y) const { return A.transpose() * (y - b); }
    Vec3 Direction(const Vec3& d) const { return A * d; }
    // this ∘ mirror across the plane n · x = d.
    Isometry ThenMirror(const Vec3& n, double d) const;
  };
  // A sequence of elements with its unfolding (DESIGN §6.1), which depends on the sequence and
  // the receiver alone: every point after a reflection is mirrored, and before[i] maps the world
  // after the reflections preceding element i into the unfolded space.
  struct Unfolded {
    std::vector<Element> elements;  // source side first
    std::vector<Isometry> before;   // per element
    Vec3 receiver = Vec3::Zero();   // the receiver, unfolded through every reflection
    // Per element, unfolded: a reflector's plane (normal, a point on it) or an edge's line
    // (direction e_z, start a).
    std::vector<Vec3> direction, point;
    std::vector<int> edges;               // the positions of the diffractions in `elements`
    std::array<double, 2> edge_length{};  // per diffraction, its wedge's length
    // The last diffraction's parameter t along its unfolded edge lies in [last_edge_t_min,
    // last_edge_t_max] for every source: where the legs after it can cross the reflectors after
    // it (ReceiverSideRange). Empty (min > max) when they cannot: the sequence has no path.
    double last_edge_t_min = 0, last_edge_t_max = 0;
  };
  // The receiver's side of the search, built once for many sources (reciprocity: the array is
  // fixed within a window, DESIGN §5.6): every sequence of reflectors and edges whose last
  // element the receiver faces and whose consecutive elements face each other, unfolded.
  struct ReceiverSide {
    Vec3 receiver = Vec3::Zero();
    Unfolded direct;  // the empty sequence: the direct path
    std::vector<Unfolded> sequences;
    // Per sequence, what the search tests first, packed so that a source's pass over thousands
    // of sequences reads one small array and touches a sequence only when these tests pass.
    struct Screen {
      int first_element = 0;  // the sequence's first element, as an index of ElementAt
      bool one_edge = false;  // exactly one diffraction: the tests below apply
      EdgeLine edge;          // its unfolded line
      LineCoordinates receiver_about_edge;  // the unfolded receiver's coordinates about it
      double t_min = 0, t_max = 0;  // on the edge, off its ends, and in ReceiverSideRange's range
    };
    std::vector<Screen> screens;
  };
  ReceiverSide Prepare(const Vec3& receiver) const;
  // Find(source, side.receiver) restricted to the prepared sequences: the same paths.
  std::vector<PropagationPath> Find(const Vec3& source, const ReceiverSide& side) const;
  // The arrivals of Find's paths (direction, delay, gains, level over the engine's bands) within
  // `dynamic_range_db` of the strongest of them, strongest first (equal levels by delay, then in
  // the search's order); an arrival whose level is not finite is left out. Without the paths'
  // points, elements and kinds, and for fewer ray tests: every candidate's level is computed
  // before its legs are tested, strongest first, until the candidates fall out of the range.
  std::vector<PathArrival> StrongestArrivals(const Vec3& source, const ReceiverSide& side,
                                             double dynamic_range_db) const;
  // Sequences the search may visit after the facing pruning (what the constructor's limit
  // counts).
  double SearchSize() const { return search_size_; }

  const Mesh& mesh() const { return mesh_; }
  const std::vector<PlanarPolygon>& polygons() const { return polygons_; }
  const std::vector<Wedge>& wedges() const { return wedges_; }
  const PathOptions& options() const { return options_; }
  // Two-edge paths dropped so far because the equal-angle iteration did not converge while its
  // last iterate lay on both edges (such an iterate is never kept). Counted across Find calls.
  std::size_t unconverged_paths() const { return unconverged_; }

 private:
  // A candidate path's nodes as Locate's stages build them: the unfolded source, diffraction
  // points and receiver (for lengths), and in the world the source, every reflection or
  // diffraction point and the receiver (for the tests and the path itself).
  struct PathNodes {
    static constexpr std::size_t kMax = PathOptions::kMaxOrder + 2;
    std::array<Vec3, kMax> unfolded;
    std::size_t num_unfolded = 0;
    std::array<Vec3, kMax> world;
    std::size_t num_world = 0;
  };
  // Calls emit(sequence, nodes) for every candidate path through the prepared sequences (the
  // direct path first), in the search's order: one that Locate places, whose legs emit must
  // still test (Unoccluded). Find sorts what it keeps by delay (core/path_candidates.cpp).
  template <typename Emit>
  void ForEachCandidate(const Vec3& source, const ReceiverSide& side, Emit&& emit) const;
  // The nodes of the path through `sequence` from source to receiver, when there is one (DESIGN
  // §6.1), but for its legs' occlusion: DiffractionPoints, ReflectionPoints, Faced. For a
  // sequence of no or two diffractions; one diffraction's point comes in closed form from the
  // sequence's Screen (ForEachCandidate), and LocateWithEdgeAt does the rest.
  bool Locate(const Unfolded& sequence, const Vec3& source, const Vec3& receiver,
              PathNodes* nodes) const;
  bool LocateWithEdgeAt(const Unfolded& sequence, double t, const Vec3& source,
                        const Vec3& receiver, PathNodes* nodes) const;
  // The two diffraction points as parameters t along their unfolded edges: the shortest unfolded
  // path (equal angles at both edges), by ShortestTwoEdgePath (core/edge_points.h). False when
  // that does not converge, or a point falls off its edge or out of the last edge's range.
  bool DiffractionPoints(const Unfolded& sequence, const Vec3& source,
                         std::array<double, 2>* t) const;
  // Where the unfolded legs cross the mirrored planes, in order, mapped back into the world;
  // false when a leg misses its reflector.
  bool ReflectionPoints(const Unfolded& sequence, const Vec3& source, const Vec3& receiver,
                        const std::array<double, 2>& t, PathNodes* nodes) const;
  // Reflections see both neighbours in front of their plane, diffractions see both in the air
  // around the edge; but for the source and the first element, which ForEachCandidate tests
  // before it calls Locate.
  bool Faced(const Unfolded& sequence, const PathNodes& nodes) const;
  // No leg is occluded (on a noisy mesh: a leg that ends on a reflector reaches it).
  bool Unoccluded(const Unfolded& sequence, const PathNodes& nodes) const;
  // Everything a valid path carries: its points, elements and kind, and its Acoustics.
  void Gains(const Unfolded& sequence, const PathNodes& nodes, PropagationPath* path) const;
  // A valid path's length, delay, arrival direction and per band the reflection factors times
  // the spreading, or the UTD chain (DESIGN §6.2). Returns the unfolded length.
  double Acoustics(const Unfolded& sequence, const PathNodes& nodes, PathArrival* out) const;
  Unfolded Unfold(std::vector<Element> elements, const Vec3& receiver) const;
  // Sets u's last_edge_t_min and _max (core/path_search.cpp): the legs after the last diffraction
  // run straight in the unfolded space, from a + t e to the unfolded receiver, and must cross each
  // reflector after it within its bounds (grown by ReflectorMarginM); each reflector bounds t by
  // linear inequalities. A necessary condition of ReflectionPoints' tests, so no path is lost.
  void ReceiverSideRange(Unfolded* u) const;
  // How far outside a reflector's bounds a reflection point may lie and still pass the tests: on
  // a noisy mesh the largest slack Reaches allows, surface_tolerance_m / kMinGrazing.
  double ReflectorMarginM() const;
  // Fills facing_ and search_size_ (core/path_search.cpp); throws InputError for a search over
  // kMaxPathSequences.
  void BuildSearch();
  // Whether point p is in front of element e (reflector: the air side of its plane; edge: the
  // air around it), as Locate tests a path's neighbours.
  bool Faces(const Element& e, const Vec3& p) const;
  // Whether a leg from `from` reaches the reflection point `to` on polygon `polygon` of a noisy
  // mesh: the first surface the ray meets is one of the polygon's triangles, near `to`.
  bool Reaches(const Vec3& from, const Vec3& to, int polygon) const;
  int NumElements() const { return static_cast<int>(polygons_.size() + wedges_.size()); }
  Element ElementAt(int k) const {
    const int np = static_cast<int>(polygons_.size());
    return k < np ? Element{false, k} : Element{true, k - np};
  }

  // Reaches' slack along a leg is the surface tolerance over the leg's grazing sine, which it
  // bounds below by kMinGrazing.
  static constexpr double kMinGrazing = 0.1;
  // A diffraction point this close to its edge's end is a path through a vertex: none.
  static constexpr double kEndTolerance = 1e-9;

  Mesh mesh_;
  PathOptions options_;
  std::vector<PlanarPolygon> polygons_;
  std::vector<BandArray> polygon_reflection_;  // √(1 − α_b) per polygon
  std::vector<Wedge> wedges_;
  std::vector<UtdWavenumber> wavenumbers_;    // per band
  std::vector<UtdWedgeAngles> wedge_angles_;  // per wedge, for fast_gains
  std::vector<Vec3> wedge_lift_;       // per wedge: Unoccluded's offset of a point on its edge
  std::vector<int> triangle_polygon_;  // per mesh triangle: its polygon, or −1
  std::vector<Eigen::AlignedBox3d> polygon_bounds_;  // per polygon: its triangles' bounds
  // facing_[a * NumElements() + b]: element b may follow element a on a path (some point of b
  // lies in front of a and some point of a in front of b).
  std::vector<char> facing_;
  double search_size_ = 0;
  std::unique_ptr<RayCaster> caster_;
  mutable std::atomic<std::size_t> unconverged_{0};
};

}  // namespace diffloc
