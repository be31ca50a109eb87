// diffloc: wedges — the convex mesh edges where sound diffracts (DESIGN §4, paper Sec. 3.1).
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// A straight convex edge between two planar faces, in the frame of the UTD (DESIGN §5.1, §6.2).
//
// Frame: e_z is the unit edge direction (a → b). For face i, n_i is its normal (into the air)
// and t_i the unit in-face direction perpendicular to e_z pointing away from the edge into the
// face. The frame is right-handed with e_z = t1 × n1, so the azimuth φ around the edge, measured
// from t1 (φ = 0) towards n1, crosses the air and reaches t2 at φ = nπ.
struct Wedge {
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
  Vec3 e_z = Vec3::UnitZ();
  Vec3 n1 = Vec3::UnitX();
  Vec3 n2 = Vec3::UnitY();
  Vec3 t1 = -Vec3::UnitY();
  Vec3 t2 = -Vec3::UnitX();
  // Interior (solid) angle θ_w ∈ (0, π); the air side spans nπ with n = 2 − θ_w/π ∈ (1, 2].
  double theta_w = 0.5 * std::numbers::pi;
  double n = 1.5;
  // How many mesh edges were merged into this wedge.
  int num_pieces = 1;

  double Length() const { return (b - a).norm(); }
  // Azimuth φ ∈ [0, 2π) of point p about the edge line, from t1 through the air (φ ≤ nπ in air).
  double Azimuth(const Vec3& p) const;
  // Closest point of the edge segment to p.
  Vec3 ClosestPoint(const Vec3& p) const;
  // Unit direction into the air halfway between the faces (azimuth nπ/2).
  Vec3 Bisector() const;
  // Whether p lies in the air around the wedge, or within `slack_m` of it (grazing along a face
  // counts as in the air: a leg across a face shared by two wedges).
  bool InAir(const Vec3& p, double slack_m) const;
};

struct WedgeOptions {
  // θ_W: an edge is a wedge candidate when the angle between its two face normals exceeds it
  // (DESIGN §4: 30°; the paper's wording is contradictory, see there).
  double theta_W_deg = 30.0;
  // Adjacent pieces (sharing a vertex and continuing in the same direction) merge into one wedge
  // when their directions agree within merge_direction_deg and their face normals within
  // merge_normal_deg. The defaults absorb the 1 cm vertex jitter of a reconstruction on a
  // 0.25 m grid (a 0.2 m piece then wanders by about 4° rms, two neighbours differ by up to
  // ~25°); a box corner (90°) never merges.
  double merge_direction_deg = 30.0;
  double merge_normal_deg = 30.0;
  // A merged chain must be straight: every vertex within straightness_m +
  // straightness_fraction × length of its fitted line; otherwise its pieces stay separate.
  double straightness_m = 0.05;
  double straightness_fraction = 0.02;
  // Merged wedges shorter than this are dropped: an edge much shorter than the wavelengths that
  // matter (0.17 m at 2 kHz; 0.1 m is about half of it) diffracts little, and a scan's noise
  // makes thousands of them, each a cone of rays per hop: most of a scan's merged wedges are
  // shorter than this. No built-in room has a shorter wedge.
  double min_length_m = 0.1;
  // Chains that continue one another without sharing a vertex (a scan's edge broken by holes,
  // non-manifold or flat pieces) join when their lines agree within merge_collinear_deg, each
  // one's ends lie within straightness_m of the other's line, the gap between them along the line
  // is at most merge_gap_m and their face normals agree within merge_normal_deg. 0 turns it off.
  double merge_gap_m = 0.1;
  double merge_collinear_deg = 10.0;
  // A real edge cut into two parallel convex edges at most bevel_max_m apart by a narrow strip of
  // triangles (a scan's simplification bevels edges) becomes one wedge between the two outer
  // faces; 0 turns it off. See CollapseBevels in wedge.cpp for the tests.
  double bevel_max_m = 0.05;
  // A wedge whose shallower face reaches less than min_face_depth_m from the edge is dropped
  // (0 keeps every wedge). A face is the planar region around the edge: triangles across
  // manifold edges whose normals stay within face_normal_deg of the face's normal. UTD's wedge
  // has faces much larger than the wavelength; a face 5 cm deep is a quarter of the clap's 2 kHz
  // wavelength and a tenth of speech's 700 Hz one. A scan's simplification leaves thousands of
  // such faces (1–3 cm bevels and ridges of noise): on the copyroom scan 634 wedges become 56
  // (BM_TracePerWindow_CopyroomScan; the README has the timings). Every built-in room's faces
  // are at least 0.2 m deep, so none loses a wedge. See FaceDepths in wedge_chains.cpp.
  double min_face_depth_m = 0.05;
  double face_normal_deg = 20.0;

  bool IsValid(std::string* error) const;
};

// Extracts the wedges of a mesh whose normals point into the air: convex manifold edges with an
// angle between normals above θ_W, collinear adjacent pieces merged. Concave edges (room corners)
// are not wedges. A zero-thickness two-sided surface (two coincident faces of opposite winding)
// has knife edges with θ_w = 0, n = 2. Boundary and non-manifold edges and edges whose two
// triangles are wound inconsistently are skipped. Each wedge is the least-squares line through its
// pieces' vertices, clipped to their extent, with area-weighted face normals. Deterministic order.
// Throws InputError for invalid options.
std::vector<Wedge> ExtractWedges(const Mesh& mesh, const WedgeOptions& options = {});

}  // namespace diffloc
