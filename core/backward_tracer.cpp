#include "core/backward_tracer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/check.h"
#include "core/error.h"
#include "core/option_check.h"

namespace diffloc {

bool TracerOptions::IsValid(std::string* error) const {
  const OptionCheck c(error);
  return c.InRange("theta_merge_deg", theta_merge_deg, 0, 90, false, true) &&
         c.InRange("delay_merge_ms", delay_merge_ms, 0, 1000) &&
         c.AtLeast("max_arrivals", max_arrivals, 1) && c.InRange("N_d", N_d, 0, 100) &&
         c.InRange("v_th", v_th, 0, 1, true) && c.InRange("edge_reach_m", edge_reach_m, 0, 10) &&
         c.InRange("max_order", max_order, 0, 8) &&
         c.InRange("max_diffractions", max_diffractions, 0, 4) &&
         c.Positive("max_length_m", max_length_m) && c.AtLeast("max_rays", max_rays, 1) &&
         wedges.IsValid(error);
}

BackwardTracer::BackwardTracer(const Mesh& mesh, const TracerOptions& options) : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("tracer options: " + why);
  wedges_ = ExtractWedges(mesh, options.wedges);
  index_ = std::make_unique<WedgeIndex>(wedges_);
  for (const Wedge& w : wedges_) wedge_spheres_.push_back({0.5 * (w.a + w.b), 0.5 * w.Length()});
  caster_ = std::make_shared<const RayCaster>(mesh);
}

std::vector<WorldDirection> BackwardTracer::MergeArrivals(
    const std::vector<WorldDirection>& directions, std::vector<int>* arrival_of) const {
  std::vector<std::size_t> order(directions.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return directions[a].energy > directions[b].energy;
  });
  const double cos_merge = std::cos(options_.theta_merge_deg * std::numbers::pi / 180.0);
  struct Cluster {
    Vec3 sum = Vec3::Zero();  // energy-weighted sum of unit directions
    double energy = 0;
    std::optional<double> delay_ms;            // its first delayed direction's delay
    double spread_sum = 0, spread_energy = 0;  // Σ E·spread and Σ E over those with a spread
  };
  std::vector<Cluster> clusters;
  std::vector<int> cluster_of(directions.size(), -1);
  for (std::size_t i : order) {
    const WorldDirection& d = directions[i];
    const Vec3 u = d.direction.normalized();
    int target = -1;
    for (std::size_t c = 0; c < clusters.size(); ++c)
      if (clusters[c].sum.normalized().dot(u) >= cos_merge &&
          (!d.delay_ms || !clusters[c].delay_ms ||
           std::abs(*d.delay_ms - *clusters[c].delay_ms) <= options_.delay_merge_ms)) {
        target = static_cast<int>(c);
        break;
      }
    if (target < 0) {
      clusters.emplace_back();
      target = static_cast<int>(clusters.size()) - 1;
    }
    if (d.delay_ms && !clusters[target].delay_ms) clusters[target].delay_ms = d.delay_ms;
    clusters[target].sum += d.energy * u;
    clusters[target].energy += d.energy;
    if (d.spread_deg) {
      // A zero energy still counts the spread (its weight is tiny, not nothing).
      const double w = std::max(d.energy, 1e-9);
      clusters[target].spread_sum += w * *d.spread_deg;
      clusters[target].spread_energy += w;
    }
    cluster_of[i] = target;
  }
  std::vector<std::size_t> by_energy(clusters.size());
  for (std::size_t c = 0; c < by_energy.size(); ++c) by_energy[c] = c;
  std::stable_sort(by_energy.begin(), by_energy.end(), [&](std::size_t a, std::size_t b) {
    return clusters[a].energy > clusters[b].energy;
  });
  std::vector<int> rank(clusters.size(), -1);
  std::vector<WorldDirection> out;
  for (std::size_t c : by_energy) {
    if (static_cast<int>(out.size()) >= options_.max_arrivals) break;
    if (clusters[c].sum.norm() < 1e-12) continue;  // opposite directions cancelled out (a sum)
    rank[c] = static_cast<int>(out.size());
    out.push_back({clusters[c].sum.normalized(), clusters[c].energy, std::nullopt, -1});
    if (clusters[c].spread_energy > 0)
      out.back().spread_deg = clusters[c].spread_sum / clusters[c].spread_energy;
  }
  if (arrival_of) {
    arrival_of->assign(directions.size(), -1);
    for (std::size_t i = 0; i < directions.size(); ++i)
      if (cluster_of[i] >= 0) (*arrival_of)[i] = rank[cluster_of[i]];
  }
  return out;
}

namespace {

// Named tolerances (metres unless said otherwise).
constexpr double kDegenerate = 1e-18;        // squared lengths below this are zero
constexpr double kEdgeEndFraction = 1e-6;    // m_d strictly inside the edge: u in (ε, 1 − ε)
constexpr double kMinPassDistance = 1e-6;    // a ray through the edge line sees no shadow side
constexpr double kVisibilityEpsilon = 1e-5;  // the occlusion test's end offset
constexpr double kSurfaceOffset = 1e-4;      // reflected rays start this far off the surface,
                                             // and other rays ignore hits nearer than this
constexpr double kDiffractionStart = 1e-3;   // diffraction rays start this far off the edge
constexpr double kUnitTolerance = 1e-9;      // |d|² − 1 for a unit direction; length budget

// Closest points of the segments p0 + s (p1 − p0) and q0 + u (q1 − q0), s, u ∈ [0, 1].
void ClosestPoints(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, double* s_out,
                   double* u_out) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, u = 0;
  if (a <= kDegenerate && e <= kDegenerate) {
    s = u = 0;
  } else if (a <= kDegenerate) {
    u = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kDegenerate) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kDegenerate ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      u = (b * s + f) / e;
      if (u < 0) {
        u = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (u > 1) {
        u = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  *s_out = s;
  *u_out = u;
}

// How far behind the hit surface an edge may lie and still count as "not behind" it: a ray aimed
// within θ_D of an edge often meets the face next to it a little before the edge.
constexpr double kBehindTolerance = 0.1;

// How close to its edge a diffraction ray ignores surfaces, and how close to an edge a ray may
// start and still diffract at it. A reconstructed mesh's faces are jittered (1 cm by default), so
// the faces that meet at an edge no longer do exactly: a thin screen becomes two sheets a few
// centimetres apart, and a cone ray that leaves its edge at a small angle to a face met that face
// after a centimetre, reflected and diffracted at the same edge again, on the lit side
// (measured on partition-clap). 5 cm is five jitter widths.
constexpr double kEdgeClearance = 0.05;

// Rounding margin of the bounding-sphere pre-test in Diffractions (m): it may only reject what
// the exact test would.
constexpr double kSphereSlack = 1e-9;

}  // namespace

std::vector<DiffractionPoint> BackwardTracer::Diffractions(const Vec3& q, const Vec3& d, double t,
                                                           bool hit, int exclude) const {
  std::vector<DiffractionPoint> out;
  if (wedges_.empty() || !(t > 0)) return out;
  const Vec3 end = q + t * d;
  // How far past the segment's end, along it, an edge may lie.
  const double behind = hit ? std::max(kBehindTolerance, options_.edge_reach_m) : kBehindTolerance;
  // Candidates: wedges near the cone of half-angle θ_D,max = acos(v_th) around the segment.
  const double tan_max =
      std::sqrt(std::max(0.0, 1 - options_.v_th * options_.v_th)) / options_.v_th;
  Box3 box(q);
  box.extend(end);
  const double pad = t * tan_max + behind;
  box.extend(box.min() - Vec3::Constant(pad)).extend(box.max() + Vec3::Constant(pad));
  for (int w : index_->Query(box)) {
    if (w == exclude) continue;
    // Necessary conditions on every point of the edge, from its bounding sphere (centre c,
    // radius h): in front of q, not beyond the segment's end, inside the cone. Rejecting here
    // changes nothing but the cost (most wedges of a scan fail it).
    const auto& [c, h] = wedge_spheres_[w];
    const Vec3 r = c - q;
    const double along = d.dot(r);
    if (along + h <= 0 || along - h > t + behind + kSphereSlack) continue;
    if ((r - along * d).norm() - h > (along + h) * tan_max + kSphereSlack) continue;
    const Wedge& wedge = wedges_[w];
    if ((wedge.ClosestPoint(q) - q).norm() < kEdgeClearance) continue;  // starts at this edge
    double s = 0, u = 0;
    ClosestPoints(q, end + behind * d, wedge.a, wedge.b, &s, &u);
    if (!(u > kEdgeEndFraction && u < 1 - kEdgeEndFraction)) continue;  // m_d inside the edge
    const Vec3 m_d = wedge.a + u * (wedge.b - wedge.a);
    const Vec3 to_edge = m_d - q;
    const double dist = to_edge.norm();
    if (dist < kMinPassDistance) continue;
    const double v_d = d.dot(to_edge) / dist;  // cos θ_D
    if (v_d < options_.v_th) continue;
    // Behind the surface the ray hits, unless within edge_reach_m of where it hits.
    if (d.dot(to_edge) > t + kBehindTolerance &&
        !(hit && (m_d - end).norm() <= options_.edge_reach_m))
      continue;
    // Hidden from q: tested just beyond the edge, off the faces' jitter.
    if (caster_->Occluded(q, m_d + kEdgeClearance * wedge.Bisector(), kVisibilityEpsilon)) continue;
    out.push_back({w, m_d, v_d});
  }
  return out;
}

std::vector<Vec3> BackwardTracer::ConeDirections(const Wedge& wedge, const Vec3& q,
                                                 const Vec3& m_d) const {
  std::vector<Vec3> out;
  const double pi = std::numbers::pi;
  const double phi_q = wedge.Azimuth(q);
  double phi_a, phi_b;  // the shadow region seen from q (DESIGN §5.1)
  if (phi_q < (wedge.n - 1) * pi) {
    phi_a = phi_q + pi;
    phi_b = wedge.n * pi;
  } else if (phi_q > pi && phi_q <= wedge.n * pi) {
    phi_a = 0;
    phi_b = phi_q - pi;
  } else {
    return out;
  }
  const Vec3 d_in = (m_d - q).normalized();
  // Keller's cone: d_out · e_z = d_in · e_z (Eq. 1); the ablation keeps d_out ⊥ e_z.
  const double cos_beta = options_.keller_cone ? d_in.dot(wedge.e_z) : 0.0;
  const double sin_beta = std::sqrt(std::max(0.0, 1 - cos_beta * cos_beta));
  for (int p = 1; p <= options_.N_d; ++p) {
    const double phi = phi_a + p * (phi_b - phi_a) / (options_.N_d + 1);
    out.push_back(cos_beta * wedge.e_z +
                  sin_beta * (std::cos(phi) * wedge.t1 + std::sin(phi) * wedge.n1));
  }
  return out;
}

void BackwardTracer::TraceRay(const Ray& ray, const RaySink& sink) const {
  const auto& [origin, direction, start_length, order, diffractions, kind, parent, wedge] = ray;
  RayPathTree* tree = sink.tree;
  TraceCounts* counts = sink.counts;
  DIFFLOC_ASSERT(std::abs(direction.squaredNorm() - 1.0) < kUnitTolerance,
                 "ray directions are unit");
  DIFFLOC_ASSERT(origin.allFinite() && std::isfinite(start_length), "rays start somewhere finite");
  const double remaining = options_.max_length_m - start_length;
  if (!(remaining > 0)) return;
  if (counts->total() >= sink.ray_limit) {
    ++counts->cut;
    return;
  }
  // A diffraction ray skips the surfaces right at its edge (kEdgeClearance).
  const double t_min = kind == RayKind::kDiffraction ? kEdgeClearance : kSurfaceOffset;
  const std::optional<Hit> hit = caster_->ClosestHit({origin, direction, t_min, remaining});
  const double t = hit ? hit->distance : remaining;
  DIFFLOC_ASSERT(t >= 0 && t <= remaining + kUnitTolerance,
                 "a segment stays within the length budget");
  const int index = static_cast<int>(tree->segments.size());
  tree->segments.push_back({origin, origin + t * direction, start_length, kind, parent, wedge});
  if (kind == RayKind::kPrimary) ++counts->direct;
  if (kind == RayKind::kReflection) ++counts->reflection;
  if (kind == RayKind::kDiffraction) ++counts->diffraction;
  if (order >= options_.max_order) return;
  if (options_.N_d > 0 && diffractions < options_.max_diffractions) {
    for (const DiffractionPoint& dp : Diffractions(origin, direction, t, hit.has_value(), wedge)) {
      const Wedge& w = wedges_[dp.wedge];
      const double length = start_length + (dp.m_d - origin).norm();
      // Children start 1 mm off the edge, into the air, so they do not hit its own faces.
      const Vec3 start = dp.m_d + kDiffractionStart * w.Bisector();
      for (const Vec3& d_out : ConeDirections(w, origin, dp.m_d))
        TraceRay({start, d_out, length, order + 1, diffractions + 1, RayKind::kDiffraction, index,
                  dp.wedge},
                 sink);
    }
  }
  if (hit) {
    const Vec3 reflected = direction - 2.0 * direction.dot(hit->normal) * hit->normal;
    TraceRay({hit->point + kSurfaceOffset * hit->normal, reflected, start_length + t, order + 1,
              diffractions, RayKind::kReflection, index, -1},
             sink);
  }
}

std::vector<RayPathTree> BackwardTracer::Trace(const Vec3& array,
                                               const std::vector<WorldDirection>& directions,
                                               TraceCounts* counts,
                                               std::vector<int>* tree_of) const {
  std::vector<RayPathTree> trees;
  TraceCounts local;
  std::vector<int> arrival_of;
  const std::vector<WorldDirection> arrivals = MergeArrivals(directions, &arrival_of);
  std::vector<int> tree_of_arrival(arrivals.size(), -1);
  for (std::size_t k = 0; k < arrivals.size(); ++k) {
    const WorldDirection& arrival = arrivals[k];
    RayPathTree tree;
    tree.direction = arrival.direction;
    tree.energy = arrival.energy;
    tree.spread_deg = arrival.spread_deg;
    // This tree's share of what the window has left (at least its primary ray).
    const int left = options_.max_rays - local.total();
    const int share = std::max(1, left / static_cast<int>(arrivals.size() - k));
    Ray primary;
    primary.origin = array;
    primary.direction = arrival.direction;
    TraceRay(primary, {&tree, &local, std::min(options_.max_rays, local.total() + share)});
    if (!tree.segments.empty()) {
      tree_of_arrival[k] = static_cast<int>(trees.size());
      trees.push_back(std::move(tree));
    }
  }
  if (tree_of) {
    tree_of->assign(directions.size(), -1);
    for (std::size_t i = 0; i < directions.size(); ++i)
      if (arrival_of[i] >= 0) (*tree_of)[i] = tree_of_arrival[arrival_of[i]];
  }
  if (counts) {
    counts->direct += local.direct;
    counts->reflection += local.reflection;
    counts->diffraction += local.diffraction;
    counts->cut += local.cut;
  }
  return trees;
}

}  // namespace diffloc
