// diffloc: diffraction-aware backward acoustic ray tracing (paper Sec. 3.2–3.3, DESIGN §5.1).
//
// From the array, one primary ray per distinct arrival goes back the way the sound came; at a
// surface it reflects, and where it passes close to a wedge it spawns N_d diffraction rays on
// Keller's cone into the wedge's shadow region. Every ray is a segment of a ray-path tree; the
// source is where the trees of different arrivals meet (the particle filter finds that).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/ray_caster.h"
#include "core/wedge.h"
#include "core/wedge_index.h"

namespace diffloc {

struct TracerOptions {
  double theta_merge_deg = 10.0;  // θ_merge: directions closer than this form one arrival
  // ... unless both carry delays (DESIGN §5.5) further apart than this: two paths from about the
  // same direction but of different lengths stay two arrivals, so that each tree's delay is one
  // path's.
  double delay_merge_ms = 1.0;
  int max_arrivals = 32;  // strongest clusters kept per window
  int N_d = 5;            // N_d: diffraction rays per diffraction (0: RA-SSL)
  double v_th = 0.95;     // v_th: diffractability threshold on v_d = cos θ_D
  // A ray aimed a few degrees off an edge often meets a surface before the edge and, by DESIGN
  // §5.1, does not diffract there ("m_d not behind the surface the segment hits"). With this > 0
  // an edge up to edge_reach_m from the ray's hit point still counts (the other conditions
  // unchanged). 0: DESIGN's rule (with 0.1 m of tolerance), which the paper preset keeps; 1 m
  // is the diffloc preset's, chosen over 0, 0.5 and 1 m on every built-in (README, Choices).
  double edge_reach_m = 1.0;
  int max_order = 3;           // reflections + diffractions per path
  int max_diffractions = 2;    // diffractions per path
  double max_length_m = 20.0;  // path length budget
  // Rays per window, over all its trees. A tree grows as about N_d^(diffractions) per arrival;
  // past the cap no ray is traced and each one refused is counted (TraceCounts::cut).
  int max_rays = 20000;
  WedgeOptions wedges;  // θ_W for the wedges of the localizer's mesh
  // Ablation: false spreads the diffraction rays in the plane perpendicular to the edge instead
  // of on Keller's cone (d_out · e_z = 0), to measure what the cone is worth.
  bool keller_cone = true;

  bool IsValid(std::string* error) const;
};

enum class RayKind { kPrimary, kReflection, kDiffraction };

// One ray of a tree: the segment origin → end, `start_length` metres along the path from the
// array at its origin.
struct RaySegment {
  Vec3 origin = Vec3::Zero();
  Vec3 end = Vec3::Zero();
  double start_length = 0;
  RayKind kind = RayKind::kPrimary;
  int parent = -1;  // index of the parent segment in the tree, -1 for the primary ray
  int wedge = -1;   // for a diffraction ray, the wedge it left
};

// The ray-path tree R_n of one arrival.
struct RayPathTree {
  Vec3 direction = Vec3::UnitX();  // world frame, towards where the sound came from
  double energy = 0;               // summed E of the merged directions
  // The front end's spread of the direction (σ, degrees; DESIGN §6.6), when it reported one: the
  // energy-weighted mean over the merged directions that carry one.
  std::optional<double> spread_deg;
  std::vector<RaySegment> segments;
};

struct TraceCounts {
  int direct = 0;  // primary rays
  int reflection = 0;
  int diffraction = 0;
  int cut = 0;  // rays not traced because the window reached TracerOptions::max_rays
  int total() const { return direct + reflection + diffraction; }
};

// An observed direction in the world frame with its energy and, for a burst's arrivals
// (DESIGN §5.5), its delay after the burst's first one and which burst of the window it is in.
struct WorldDirection {
  WorldDirection() = default;
  WorldDirection(const Vec3& direction_, double energy_,
                 std::optional<double> delay_ms_ = std::nullopt, int burst_ = -1)
      : direction(direction_), energy(energy_), delay_ms(delay_ms_), burst(burst_) {}

  Vec3 direction = Vec3::UnitX();
  double energy = 1.0;
  std::optional<double> delay_ms;
  int burst = -1;
  std::optional<double> spread_deg;  // the front end's σ of the direction, degrees, if reported
  int hop = -1;                      // which hop of the window it was heard in (from 0; -1 unknown)
};

// A ray's diffraction at one wedge: where (m_d) and how well (v_d = cos θ_D).
struct DiffractionPoint {
  int wedge = -1;
  Vec3 m_d = Vec3::Zero();
  double v_d = 0;
};

class BackwardTracer {
 public:
  // Extracts the wedges of `mesh` (whose normals face the air) and builds the ray caster and the
  // wedge index. Throws InputError for invalid options.
  BackwardTracer(const Mesh& mesh, const TracerOptions& options);

  // Merges the window's directions into arrivals (strongest first; a direction joins the first
  // cluster whose mean lies within θ_merge) and traces one tree per arrival from `array`. The
  // window's max_rays are shared out evenly over its arrivals (what one tree leaves unused goes to
  // the next); `counts` (added to) tells how many rays of each kind were made and how many cut.
  // `tree_of`, when given, gets for each input direction the index of the tree its arrival grew
  // (−1 when the arrival was beyond max_arrivals or its tree is empty).
  std::vector<RayPathTree> Trace(const Vec3& array, const std::vector<WorldDirection>& directions,
                                 TraceCounts* counts = nullptr,
                                 std::vector<int>* tree_of = nullptr) const;

  // The merge step alone: (mean direction, summed energy) per cluster, strongest first (a
  // direction joins the first cluster within θ_merge whose delay, when both have one, is within
  // delay_merge_ms of its own);
  // `arrival_of` gets each input direction's cluster index in the output (−1 when cut).
  std::vector<WorldDirection> MergeArrivals(const std::vector<WorldDirection>& directions,
                                            std::vector<int>* arrival_of = nullptr) const;

  // The diffraction condition (DESIGN §5.1) for the segment q → q + t·d (t = distance to the
  // surface it hits when `hit`, else its length budget): every wedge, other than `exclude`, with
  // v_d ≥ v_th, m_d inside the edge, not behind the hit surface (or within edge_reach_m of the
  // hit point) and visible from q.
  std::vector<DiffractionPoint> Diffractions(const Vec3& q, const Vec3& d, double t, bool hit,
                                             int exclude) const;

  // The N_d directions on Keller's cone at m_d (same angle to the edge as q → m_d), azimuths
  // spread evenly strictly inside the wedge's shadow region seen from q; empty when q sees no
  // shadow region.
  std::vector<Vec3> ConeDirections(const Wedge& wedge, const Vec3& q, const Vec3& m_d) const;

  const std::vector<Wedge>& wedges() const { return wedges_; }
  const TracerOptions& options() const { return options_; }
  const RayCaster& caster() const { return *caster_; }
  // The caster, shared (the particle filter holds it too).
  std::shared_ptr<const RayCaster> shared_caster() const { return caster_; }

 private:
  // One ray to trace: where it starts, how long the path is there, and what it continues.
  struct Ray {
    Vec3 origin, direction;   // direction: unit
    double start_length = 0;  // the path's length at origin, m
    int order = 0;            // reflections and diffractions before it
    int diffractions = 0;     // diffractions before it
    RayKind kind = RayKind::kPrimary;
    int parent = -1;  // the segment it continues, in the tree (−1 for a primary ray)
    int wedge = -1;   // the wedge it leaves (diffraction rays), else −1
  };
  // Where a tree's rays go: its segments, the window's counts, and the count the tree stops at.
  struct RaySink {
    RayPathTree* tree;    // never null
    TraceCounts* counts;  // never null
    int ray_limit;
  };
  // Traces `ray` and, depth first, its reflections and diffractions (DESIGN §5.1).
  void TraceRay(const Ray& ray, const RaySink& sink) const;

  TracerOptions options_;
  std::vector<Wedge> wedges_;
  // Each wedge's midpoint and half length: a bounding sphere for the cheap cone test.
  std::vector<std::pair<Vec3, double>> wedge_spheres_;
  std::unique_ptr<WedgeIndex> index_;
  std::shared_ptr<const RayCaster> caster_;
};

}  // namespace diffloc
