#include "core/propagation_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/edge_points.h"
#include "core/error.h"
#include "core/utd.h"

namespace diffloc {

bool PathOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) { return InvalidBecause(error, why); };
  if (max_order < 0 || max_order > kMaxOrder)
    return fail("max_order must be in [0, " + std::to_string(kMaxOrder) + "]");
  if (max_diffractions < 0 || max_diffractions > 2)
    return fail("max_diffractions must be in [0, 2]");
  if (max_reflections < 0 || max_reflections > 6) return fail("max_reflections must be in [0, 6]");
  if (max_order_two_diffractions < 2 || max_order_two_diffractions > kMaxOrder)
    return fail("max_order_two_diffractions must be in [2, " + std::to_string(kMaxOrder) + "]");
  if (first_gain_band < 0 || last_gain_band >= kNumBands || first_gain_band > last_gain_band)
    return fail("gain bands must be within 0 .. 7, first before last");
  if (!std::isfinite(speed_of_sound) || !(speed_of_sound > 0))
    return fail("speed of sound must be positive");
  if (rank_before_rays_max_candidates < 0) return fail("rank_before_rays_max_candidates < 0");
  if (!std::isfinite(edge_offset_m) || !(edge_offset_m > 0))
    return fail("edge offset must be positive");
  if (!std::isfinite(surface_tolerance_m) || surface_tolerance_m < 0 || surface_tolerance_m > 0.5)
    return fail("surface tolerance must be in [0, 0.5] m");
  if (!std::isfinite(fit_angle_deg) || !(fit_angle_deg > 0) || fit_angle_deg > 45)
    return fail("fit angle must be in (0, 45] degrees");
  return wedges.IsValid(error);
}

double GainLevelDb(const BandComplex& gain, int first, int last) {
  double energy = 0;
  for (int b = first; b <= last; ++b) energy += std::norm(gain[b]);
  return 10.0 * std::log10(std::max(energy, 1e-300));
}

BandArray PropagationPath::GainDb() const {
  BandArray db;
  for (int b = 0; b < kNumBands; ++b)
    db[b] = 20.0 * std::log10(std::max(std::abs(gain[b]), 1e-300));
  return db;
}

namespace {

// Azimuth about the wedge clamped into [0, nπ] (a point grazing face 1 may come out as 2π − ε).
double AirAzimuth(const Wedge& w, const Vec3& p) {
  const double phi = w.Azimuth(p);
  return phi > w.n * std::numbers::pi
             ? (phi > std::numbers::pi * (1 + 0.5 * w.n) ? 0.0 : w.n * std::numbers::pi)
             : phi;
}

std::string KindName(const std::vector<bool>& is_diffraction) {
  if (is_diffraction.empty()) return "direct";
  std::string kind;
  bool have_last = false, last = false;
  for (bool d : is_diffraction) {
    if (have_last && d == last) continue;
    if (!kind.empty()) kind += "-";
    kind += d ? "diffraction" : "reflection";
    have_last = true;
    last = d;
  }
  return kind;
}

}  // namespace

PathFinder::PathFinder(const Mesh& mesh, const PathOptions& options)
    : mesh_(mesh), options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("path options: " + why);
  if (options.surface_tolerance_m > 0) {
    PlanarPolygonOptions fit = options.polygons;
    fit.angle_tolerance_rad = options.fit_angle_deg * std::numbers::pi / 180.0;
    fit.offset_tolerance_m = options.surface_tolerance_m;
    polygons_ = FitPlanarRegions(mesh_, fit);
  } else {
    polygons_ = MergeCoplanarTriangles(mesh_, options.polygons);
  }
  triangle_polygon_.assign(mesh_.NumTriangles(), -1);
  polygon_bounds_.resize(polygons_.size());
  for (std::size_t p = 0; p < polygons_.size(); ++p)
    for (int t : polygons_[p].triangles) {
      triangle_polygon_[t] = static_cast<int>(p);
      for (int v = 0; v < 3; ++v) polygon_bounds_[p].extend(mesh_.Vertex(t, v));
    }
  for (const PlanarPolygon& p : polygons_) {
    const std::string& name =
        mesh_.material_names.empty() ? std::string("default") : mesh_.material_names[p.material];
    const Material* m = FindMaterial(name);
    if (!m) throw InputError("material '" + name + "' is not in the material table");
    polygon_reflection_.push_back(m->ReflectionFactor());
  }
  if (options.max_diffractions > 0) wedges_ = ExtractWedges(mesh_, options.wedges);
  for (const Wedge& w : wedges_) {
    wedge_angles_.emplace_back(w.n);
    // Twice the tolerance: the bisector leaves a face at 45° or less, and a leg across a face
    // shared by two edges must clear that face's noise.
    wedge_lift_.push_back(std::max(options_.edge_offset_m, 2 * options_.surface_tolerance_m) *
                          w.Bisector());
  }

  for (int b = 0; b < kNumBands; ++b)
    wavenumbers_.emplace_back(Wavenumber(b, options_.speed_of_sound));
  BuildSearch();
  caster_ = std::make_unique<RayCaster>(mesh_);
}

bool PathFinder::Faces(const Element& e, const Vec3& p) const {
  const double tol = options_.surface_tolerance_m;
  if (!e.diffraction) return polygons_[e.index].SignedDistance(p) > (tol > 0 ? -tol : 1e-9);
  return wedges_[e.index].InAir(p, tol);
}

bool PathFinder::Reaches(const Vec3& from, const Vec3& to, int polygon) const {
  const Vec3 d = to - from;
  const double length = d.norm();
  if (!(length > 0)) return false;
  const double grazing = std::max(std::abs(d.dot(polygons_[polygon].normal)) / length, kMinGrazing);
  const double slack = options_.surface_tolerance_m / grazing;
  // The hit lies on one of the polygon's triangles within `slack` of `to`: a far point cannot.
  if (polygon_bounds_[polygon].exteriorDistance(to) > slack + 1e-6) return false;
  const std::optional<Hit> hit = caster_->ClosestHit({from, d, 0.0, length + slack});
  return hit && hit->distance >= length - slack && triangle_polygon_[hit->triangle] == polygon;
}

double PathFinder::ReflectorMarginM() const {
  // Exact planes: PolygonContains' 1e-7 m, grown for the coplanar merge's angle tolerance.
  constexpr double kRoundingM = 1e-4;
  return options_.surface_tolerance_m / kMinGrazing + kRoundingM;
}

bool PathFinder::Locate(const Unfolded& u, const Vec3& S, const Vec3& R, PathNodes* nodes) const {
  // The unfolding (DESIGN §6.1) comes prepared with the sequence.
  std::array<double, 2> t{};
  nodes->num_unfolded = nodes->num_world = 0;  // what the stages fill, in order
  return DiffractionPoints(u, S, &t) && ReflectionPoints(u, S, R, t, nodes) && Faced(u, *nodes);
}

bool PathFinder::LocateWithEdgeAt(const Unfolded& u, double t, const Vec3& S, const Vec3& R,
                                  PathNodes* nodes) const {
  nodes->num_unfolded = nodes->num_world = 0;  // what the stages fill, in order
  return ReflectionPoints(u, S, R, {t, 0.0}, nodes) && Faced(u, *nodes);
}

bool PathFinder::DiffractionPoints(const Unfolded& u, const Vec3& S,
                                   std::array<double, 2>* t_out) const {
  std::array<double, 2>& t = *t_out;
  const Vec3& R_u = u.receiver;
  const std::size_t nd = u.edges.size();
  const std::array<double, 2>& len = u.edge_length;
  if (nd == 2) {
    t = {0.5 * len[0], 0.5 * len[1]};
    const EdgeLine edge0{u.point[u.edges[0]], u.direction[u.edges[0]]};
    const EdgeLine edge1{u.point[u.edges[1]], u.direction[u.edges[1]]};
    const TwoEdgeResult found = ShortestTwoEdgePath(edge0, edge1, S, R_u, &t);
    if (found == TwoEdgeResult::kAtCrossing) return false;  // a path through a vertex
    if (found == TwoEdgeResult::kNotConverged) {
      // Without a fixed point there is no path on these edges. Count the cases where the last
      // iterate lay on both edges, i.e. where a wrong path would have been kept.
      if (t[0] > 0 && t[0] < len[0] && t[1] > 0 && t[1] < len[1]) ++unconverged_;
      return false;
    }
  }
  for (std::size_t j = 0; j < nd; ++j)
    if (!(t[j] > kEndTolerance && t[j] < len[j] - kEndTolerance)) return false;
  return nd == 0 || (t[nd - 1] >= u.last_edge_t_min && t[nd - 1] <= u.last_edge_t_max);
}

bool PathFinder::ReflectionPoints(const Unfolded& u, const Vec3& S, const Vec3& R,
                                  const std::array<double, 2>& t, PathNodes* out) const {
  const std::vector<Element>& sequence = u.elements;
  PathNodes& nodes = *out;
  auto& nodes_u = nodes.unfolded;
  auto& points = nodes.world;
  nodes_u[nodes.num_unfolded++] = S;
  for (std::size_t j = 0; j < u.edges.size(); ++j)
    nodes_u[nodes.num_unfolded++] = u.point[u.edges[j]] + t[j] * u.direction[u.edges[j]];
  nodes_u[nodes.num_unfolded++] = u.receiver;
  points[nodes.num_world++] = S;
  std::size_t leg = 0;
  double lambda_prev = 0;
  const double margin = ReflectorMarginM();
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (sequence[i].diffraction) {
      points[nodes.num_world++] = u.before[i].Inverse(nodes_u[leg + 1]);
      ++leg;
      lambda_prev = 0;
      continue;
    }
    const Vec3& n_u = u.direction[i];
    const Vec3& p_u = u.point[i];
    const Vec3& x0 = nodes_u[leg];
    const Vec3& x1 = nodes_u[leg + 1];
    const double denom = n_u.dot(x1 - x0);
    if (std::abs(denom) < 1e-12) return false;
    const double lambda = n_u.dot(p_u - x0) / denom;
    if (!(lambda > lambda_prev + 1e-9 && lambda < 1.0 - 1e-9)) return false;
    lambda_prev = lambda;
    const Vec3 hit = u.before[i].Inverse(x0 + lambda * (x1 - x0));
    // On a noisy mesh the leg's ray test (Unoccluded) checks containment; a point farther from
    // the reflector's bounds than any slack Reaches allows fails it for certain.
    const int polygon = sequence[i].index;
    if (options_.surface_tolerance_m == 0
            ? !PolygonContains(mesh_, polygons_[polygon], hit, 1e-7)
            : options_.prune_early &&
                  polygon_bounds_[polygon].squaredExteriorDistance(hit) > margin * margin)
      return false;
    points[nodes.num_world++] = hit;
  }
  points[nodes.num_world++] = R;
  return true;
}

bool PathFinder::Faced(const Unfolded& u, const PathNodes& nodes) const {
  const std::vector<Element>& sequence = u.elements;
  const auto& points = nodes.world;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const Vec3& prev = points[i];
    const Vec3& next = points[i + 2];
    // Edges: in the air or grazing along a face (a leg across a face shared by two wedges). The
    // source (i = 0's prev) faces the first element: ForEachCandidate tested it.
    if ((i > 0 && !Faces(sequence[i], prev)) || !Faces(sequence[i], next)) return false;
  }
  return true;
}

bool PathFinder::Unoccluded(const Unfolded& u, const PathNodes& nodes) const {
  const std::vector<Element>& sequence = u.elements;
  const auto& points = nodes.world;
  const std::size_t num_points = nodes.num_world;
  const double tol = options_.surface_tolerance_m;
  auto lifted = [&](std::size_t k) -> Vec3 {  // point k, off its edge (or noisy reflector)
    if (k == 0 || k == num_points - 1) return points[k];
    const Element& e = sequence[k - 1];
    if (e.diffraction) return points[k] + wedge_lift_[e.index];
    return tol > 0 ? Vec3(points[k] + tol * polygons_[e.index].normal) : points[k];
  };
  for (std::size_t k = 0; k + 1 < num_points; ++k) {
    const bool ends_on_reflector = k + 2 < num_points && !sequence[k].diffraction;
    if (tol > 0 && ends_on_reflector) {
      if (!Reaches(lifted(k), points[k + 1], sequence[k].index)) return false;
    } else if (caster_->Occluded(lifted(k), lifted(k + 1), 1e-5)) {
      return false;
    }
  }
  return true;
}

void PathFinder::Gains(const Unfolded& u, const PathNodes& nodes, PropagationPath* path) const {
  const std::vector<Element>& sequence = u.elements;
  PropagationPath& out = *path;
  out = PropagationPath{};
  out.points.assign(nodes.world.begin(), nodes.world.begin() + nodes.num_world);
  for (const Element& e : sequence) {
    out.elements.push_back(e.index);
    out.is_diffraction.push_back(e.diffraction);
    ++(e.diffraction ? out.diffractions : out.reflections);
  }
  out.order = static_cast<int>(sequence.size());
  out.kind = KindName(out.is_diffraction);
  PathArrival arrival;
  out.length_m = Acoustics(u, nodes, &arrival);
  out.delay_s = arrival.delay_s;
  out.arrival_dir = arrival.arrival_dir;
  out.gain = arrival.gain;
}

double PathFinder::Acoustics(const Unfolded& u, const PathNodes& nodes,
                             PathArrival* arrival) const {
  // DESIGN §6.2: reflection factors times the direct 1/L spreading, or the UTD chain
  // (e^{−jks₁}/s₁) Π D_i √(acc_i / (s_{i+1}(acc_i + s_{i+1}))) e^{−jk s_{i+1}}, where acc_i is the
  // unfolded distance from the source to edge i.
  const std::vector<Element>& sequence = u.elements;
  const std::size_t m = sequence.size();
  const std::size_t nd = u.edges.size();
  const auto& nodes_u = nodes.unfolded;
  const auto& points = nodes.world;
  const std::size_t num_points = nodes.num_world;
  const Vec3& R = points[num_points - 1];
  PathArrival& out = *arrival;
  BandArray reflection;
  reflection.fill(1.0);
  for (const Element& e : sequence)
    if (!e.diffraction)
      for (int b = 0; b < kNumBands; ++b) reflection[b] *= polygon_reflection_[e.index][b];
  std::array<double, PathNodes::kMax> s{};  // unfolded distances between source, edges, receiver
  double length_m = 0;
  for (std::size_t k = 0; k + 1 < nodes.num_unfolded; ++k) {
    s[k] = (nodes_u[k + 1] - nodes_u[k]).norm();
    length_m += s[k];
  }
  out.delay_s = length_m / options_.speed_of_sound;
  out.arrival_dir = (points[num_points - 2] - R).normalized();

  std::array<UtdGeometry, 2> utd;
  std::array<int, 2> wedge{};  // per diffraction, its wedge's index
  std::array<double, 2> spread_source{};
  {
    double acc = s[0];
    std::size_t j = 0;
    for (std::size_t i = 0; i < m; ++i) {
      if (!sequence[i].diffraction) continue;
      const Wedge& w = wedges_[sequence[i].index];
      const Vec3& q = points[i + 1];
      const Vec3 incident = (q - points[i]).normalized();
      UtdGeometry& g = utd[j];
      g.n = w.n;
      g.phi_source = AirAzimuth(w, points[i]);
      g.phi_receiver = AirAzimuth(w, points[i + 2]);
      g.beta0 = std::acos(std::clamp(incident.dot(w.e_z), -1.0, 1.0));
      // L_i uses the distances to the neighbouring source, edge or receiver (not the accumulated
      // one), which keeps double diffraction reciprocal; the spreading below uses acc.
      g.s_source = s[j];
      g.s_receiver = s[j + 1];
      spread_source[j] = acc;
      wedge[j] = sequence[i].index;
      acc += s[j + 1];
      ++j;
    }
  }
  // With fast_gains only the level is wanted: the legs' propagation phases e^{−jks}, whose
  // modulus is 1, are left out (a sincos of a large argument each), and D is tabulated.
  const bool fast = options_.fast_gains;
  std::array<std::optional<UtdCoefficientAt>, 2> D;
  std::array<double, 2> spread{};
  for (std::size_t j = 0; j < nd; ++j) {
    if (fast) {
      D[j].emplace(utd[j], wedge_angles_[wedge[j]]);
    } else {
      D[j].emplace(utd[j]);
    }
    const double acc = spread_source[j], next = utd[j].s_receiver;
    spread[j] = std::sqrt(acc / (next * (acc + next)));
  }
  for (int b = options_.first_gain_band; b <= options_.last_gain_band; ++b) {
    const double k = Wavenumber(b, options_.speed_of_sound);
    std::complex<double> p;
    if (nd == 0) {
      p = fast ? 1.0 / length_m : std::polar(1.0 / length_m, -k * length_m);
    } else {
      p = fast ? 1.0 / s[0] : std::polar(1.0 / s[0], -k * s[0]);
      for (std::size_t j = 0; j < nd; ++j) {
        if (fast) {
          p *= D[j]->Tabulated(wavenumbers_[b]) * spread[j];
        } else {
          p *= (*D[j])(k)*spread[j] * std::polar(1.0, -k * utd[j].s_receiver);
        }
      }
    }
    out.gain[b] = reflection[b] * p;
  }
  out.level_db = GainLevelDb(out.gain, options_.first_gain_band, options_.last_gain_band);
  return length_m;
}

}  // namespace diffloc
