#include "core/propagation_paths.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/utd.h"

namespace diffloc {

bool PathOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) { return InvalidBecause(error, why); };
  if (max_order < 0 || max_order > 6) return fail("max_order must be in [0, 6]");
  if (max_diffractions < 0 || max_diffractions > 2)
    return fail("max_diffractions must be in [0, 2]");
  if (!std::isfinite(speed_of_sound) || !(speed_of_sound > 0))
    return fail("speed of sound must be positive");
  if (!std::isfinite(edge_offset_m) || !(edge_offset_m > 0))
    return fail("edge offset must be positive");
  return wedges.IsValid(error);
}

BandArray PropagationPath::GainDb() const {
  BandArray db;
  for (int b = 0; b < kNumBands; ++b)
    db[b] = 20.0 * std::log10(std::max(std::abs(gain[b]), 1e-300));
  return db;
}

namespace {

// An isometry x ↦ A x + b (a composition of mirrors).
struct Isometry {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Vec3 b = Vec3::Zero();
  Vec3 operator()(const Vec3& x) const { return A * x + b; }
  Vec3 Inverse(const Vec3& y) const { return A.transpose() * (y - b); }
  Vec3 Direction(const Vec3& d) const { return A * d; }
  // this ∘ mirror across the plane n · x = d.
  Isometry ThenMirror(const Vec3& n, double d) const {
    const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
    return {A * M, A * (2.0 * d * n) + b};
  }
};

// The point on the line a + t e (e unit) where |P − Q| + |Q − R| is least: the equal-angle point
// (unfold P and R into one plane around the line). Returns t.
double EqualAngleParameter(const Vec3& a, const Vec3& e, const Vec3& P, const Vec3& R) {
  const double zp = (P - a).dot(e), zr = (R - a).dot(e);
  const double rp = (P - a - zp * e).norm(), rr = (R - a - zr * e).norm();
  if (rp + rr <= 0) return 0.5 * (zp + zr);
  return zp + (zr - zp) * rp / (rp + rr);
}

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
  polygons_ = MergeCoplanarTriangles(mesh_, options.polygons);
  for (const PlanarPolygon& p : polygons_) {
    const std::string& name =
        mesh_.material_names.empty() ? std::string("default") : mesh_.material_names[p.material];
    const Material* m = FindMaterial(name);
    if (!m) throw InputError("material '" + name + "' is not in the material table");
    polygon_reflection_.push_back(m->ReflectionFactor());
  }
  if (options.max_diffractions > 0) wedges_ = ExtractWedges(mesh_, options.wedges);
  // The search visits every sequence of reflectors and edges up to max_order: refuse a mesh on
  // which that would not finish (a raw scan with thousands of wedges) instead of hanging.
  const double elements = static_cast<double>(polygons_.size() + wedges_.size());
  double sequences = 0, power = 1;
  for (int k = 1; k <= options.max_order; ++k) sequences += (power *= elements);
  if (sequences > kMaxPathSequences)
    throw InputError("path search: " + std::to_string(polygons_.size()) + " reflectors and " +
                     std::to_string(wedges_.size()) + " wedges at order " +
                     std::to_string(options.max_order) + " would test about " +
                     std::to_string(static_cast<long long>(sequences)) +
                     " sequences; lower the order or the diffractions, or simulate on a simpler "
                     "(true) room mesh");
  caster_ = std::make_unique<RayCaster>(mesh_);
}

std::vector<PropagationPath> PathFinder::Find(const Vec3& source, const Vec3& receiver) const {
  std::vector<PropagationPath> paths;
  std::vector<Element> sequence;
  PropagationPath direct;
  if (Evaluate(sequence, source, receiver, &direct)) paths.push_back(direct);
  Enumerate(&sequence, 0, source, receiver, &paths);
  std::stable_sort(
      paths.begin(), paths.end(),
      [](const PropagationPath& a, const PropagationPath& b) { return a.delay_s < b.delay_s; });
  return paths;
}

void PathFinder::Enumerate(std::vector<Element>* sequence, int diffractions, const Vec3& source,
                           const Vec3& receiver, std::vector<PropagationPath>* out) const {
  if (static_cast<int>(sequence->size()) >= options_.max_order) return;
  auto visit = [&](Element e) {
    if (!sequence->empty() && sequence->back().diffraction == e.diffraction &&
        sequence->back().index == e.index)
      return;  // the same reflector or edge twice in a row
    sequence->push_back(e);
    PropagationPath path;
    if (Evaluate(*sequence, source, receiver, &path)) out->push_back(std::move(path));
    Enumerate(sequence, diffractions + e.diffraction, source, receiver, out);
    sequence->pop_back();
  };
  for (std::size_t p = 0; p < polygons_.size(); ++p) visit({false, static_cast<int>(p)});
  if (diffractions < options_.max_diffractions)
    for (std::size_t w = 0; w < wedges_.size(); ++w) visit({true, static_cast<int>(w)});
}

bool PathFinder::Evaluate(const std::vector<Element>& sequence, const Vec3& S, const Vec3& R,
                          PropagationPath* path) const {
  // 1. Unfold: every point after a reflection is mirrored (DESIGN §6.1). T_before[i] maps the
  // world after the reflections preceding element i into the unfolded space.
  const std::size_t m = sequence.size();
  std::vector<Isometry> before(m);
  Isometry T;
  std::vector<int> diffraction_elements;
  for (std::size_t i = 0; i < m; ++i) {
    before[i] = T;
    if (sequence[i].diffraction) {
      diffraction_elements.push_back(static_cast<int>(i));
    } else {
      const PlanarPolygon& poly = polygons_[sequence[i].index];
      T = T.ThenMirror(poly.normal, poly.offset);
    }
  }
  const Vec3 R_u = T(R);

  // 2. Diffraction points: the shortest unfolded path through the mirrored edges (equal angles
  // at every edge). One edge: closed form; two: alternate closed forms until converged.
  const std::size_t nd = diffraction_elements.size();
  std::vector<Vec3> line_a(nd), line_e(nd);
  std::vector<double> t(nd), len(nd);
  for (std::size_t j = 0; j < nd; ++j) {
    const int i = diffraction_elements[j];
    const Wedge& w = wedges_[sequence[i].index];
    line_a[j] = before[i](w.a);
    line_e[j] = before[i].Direction(w.e_z);
    len[j] = w.Length();
  }
  auto point_on = [&](std::size_t j) -> Vec3 { return line_a[j] + t[j] * line_e[j]; };
  if (nd == 1) {
    t[0] = EqualAngleParameter(line_a[0], line_e[0], S, R_u);
  } else if (nd == 2) {
    t[0] = 0.5 * len[0];
    t[1] = 0.5 * len[1];
    bool converged = false;
    for (int iter = 0; iter < 1000 && !converged; ++iter) {
      const double t0 = EqualAngleParameter(line_a[0], line_e[0], S, point_on(1));
      t[0] = t0;
      const double t1 = EqualAngleParameter(line_a[1], line_e[1], point_on(0), R_u);
      const double change = std::abs(t1 - t[1]);
      t[1] = t1;
      converged = change < 1e-13 && iter > 0;
    }
    if (!converged) {
      // Without a fixed point there is no path on these edges. The iterate was kept before; count
      // the cases where it lay on both edges, i.e. where a wrong path would have been kept.
      if (t[0] > 0 && t[0] < len[0] && t[1] > 0 && t[1] < len[1]) ++unconverged_;
      return false;
    }
  }
  constexpr double kEndTolerance = 1e-9;
  for (std::size_t j = 0; j < nd; ++j)
    if (!(t[j] > kEndTolerance && t[j] < len[j] - kEndTolerance)) return false;

  // 3. Reflection points: where the unfolded legs cross the mirrored planes, in order.
  std::vector<Vec3> nodes_u{S};
  for (std::size_t j = 0; j < nd; ++j) nodes_u.push_back(point_on(j));
  nodes_u.push_back(R_u);
  std::vector<Vec3> points{S};
  std::size_t leg = 0;
  double lambda_prev = 0;
  for (std::size_t i = 0; i < m; ++i) {
    if (sequence[i].diffraction) {
      points.push_back(before[i].Inverse(nodes_u[leg + 1]));
      ++leg;
      lambda_prev = 0;
      continue;
    }
    const PlanarPolygon& poly = polygons_[sequence[i].index];
    const Vec3 n_u = before[i].Direction(poly.normal);
    const Vec3 p_u = before[i](poly.offset * poly.normal);
    const Vec3& x0 = nodes_u[leg];
    const Vec3& x1 = nodes_u[leg + 1];
    const double denom = n_u.dot(x1 - x0);
    if (std::abs(denom) < 1e-12) return false;
    const double lambda = n_u.dot(p_u - x0) / denom;
    if (!(lambda > lambda_prev + 1e-9 && lambda < 1.0 - 1e-9)) return false;
    lambda_prev = lambda;
    const Vec3 hit = before[i].Inverse(x0 + lambda * (x1 - x0));
    if (!PolygonContains(mesh_, poly, hit, 1e-7)) return false;
    points.push_back(hit);
  }
  points.push_back(R);

  // 4. Validity in the world: reflections see both neighbours in front of their plane;
  // diffractions see both in the air around the edge; no leg is occluded.
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3& prev = points[i];
    const Vec3& next = points[i + 2];
    if (sequence[i].diffraction) {
      const Wedge& w = wedges_[sequence[i].index];
      const double limit = w.n * std::numbers::pi;
      // In the air or grazing along a face (a leg across a face shared by two wedges).
      auto in_air = [&](double phi) {
        return phi <= limit + 1e-9 || phi >= 2 * std::numbers::pi - 1e-9;
      };
      if (!in_air(w.Azimuth(prev)) || !in_air(w.Azimuth(next))) return false;
    } else {
      const PlanarPolygon& poly = polygons_[sequence[i].index];
      if (!(poly.SignedDistance(prev) > 1e-9 && poly.SignedDistance(next) > 1e-9)) return false;
    }
  }
  auto lifted = [&](std::size_t k) -> Vec3 {  // point k, off its edge if it is on one
    if (k == 0 || k == points.size() - 1 || !sequence[k - 1].diffraction) return points[k];
    const Wedge& w = wedges_[sequence[k - 1].index];
    return points[k] + options_.edge_offset_m * w.Bisector();
  };
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
    if (caster_->Occluded(lifted(k), lifted(k + 1), 1e-5)) return false;

  // 5. Gains (DESIGN §6.2): reflection factors times the direct 1/L spreading, or the UTD chain
  // (e^{−jks₁}/s₁) Π D_i √(acc_i / (s_{i+1}(acc_i + s_{i+1}))) e^{−jk s_{i+1}}, where acc_i is the
  // unfolded distance from the source to edge i.
  PropagationPath& out = *path;
  out = PropagationPath{};
  out.points = points;
  BandArray reflection;
  reflection.fill(1.0);
  for (std::size_t i = 0; i < m; ++i) {
    out.elements.push_back(sequence[i].index);
    out.is_diffraction.push_back(sequence[i].diffraction);
    if (sequence[i].diffraction) {
      ++out.diffractions;
    } else {
      ++out.reflections;
      for (int b = 0; b < kNumBands; ++b)
        reflection[b] *= polygon_reflection_[sequence[i].index][b];
    }
  }
  out.order = static_cast<int>(m);
  out.kind = KindName(out.is_diffraction);
  std::vector<double> s;  // unfolded distances between source, edges and receiver
  for (std::size_t k = 0; k + 1 < nodes_u.size(); ++k)
    s.push_back((nodes_u[k + 1] - nodes_u[k]).norm());
  for (double d : s) out.length_m += d;
  out.delay_s = out.length_m / options_.speed_of_sound;
  out.arrival_dir = (points[points.size() - 2] - R).normalized();

  std::vector<UtdGeometry> utd(nd);
  std::vector<double> spread_source(nd);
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
      acc += s[j + 1];
      ++j;
    }
  }
  for (int b = 0; b < kNumBands; ++b) {
    const double k = Wavenumber(b, options_.speed_of_sound);
    std::complex<double> p;
    if (nd == 0) {
      p = std::polar(1.0 / out.length_m, -k * out.length_m);
    } else {
      p = std::polar(1.0 / s[0], -k * s[0]);
      for (std::size_t j = 0; j < nd; ++j) {
        const double acc = spread_source[j], next = utd[j].s_receiver;
        p *= UtdCoefficient(utd[j], k) * std::sqrt(acc / (next * (acc + next))) *
             std::polar(1.0, -k * next);
      }
    }
    out.gain[b] = reflection[b] * p;
  }
  return true;
}

}  // namespace diffloc
