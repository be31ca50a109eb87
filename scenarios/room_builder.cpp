#include "scenarios/room_builder.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/error.h"
#include "core/option_check.h"
#include "core/random_vec3.h"

namespace diffloc {

Box3 BoxObstacle::Bounds() const {
  const Vec3 lo(center_xy.x() - 0.5 * size.x(), center_xy.y() - 0.5 * size.y(), 0.0);
  return Box3(lo, lo + size);
}

std::vector<FloorRect> BoxRoom::Plan() const {
  if (!footprint.empty()) return footprint;
  return {FloorRect{0, 0, size.x(), size.y()}};
}

bool BoxRoom::InPlan(double x, double y) const {
  for (const FloorRect& r : Plan())
    if (r.Contains(x, y)) return true;
  return false;
}

bool BoxRoom::InAir(const Vec3& p) const {
  if (!(p.z() > 0 && p.z() < size.z()) || !InPlan(p.x(), p.y())) return false;
  for (const BoxObstacle& o : obstacles)
    if (o.Bounds().contains(p)) return false;
  return true;
}

bool BoxRoom::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) { return InvalidBecause(error, why); };
  if (!std::isfinite(size.z()) || !(size.z() > 0))
    return fail("size: the height (z) must be positive");
  if (footprint.empty() && (!size.allFinite() || !(size.minCoeff() > 0)))
    return fail("size: every extent must be positive");
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const FloorRect& r = footprint[i];
    if (!std::isfinite(r.x0) || !std::isfinite(r.x1) || !std::isfinite(r.y0) ||
        !std::isfinite(r.y1) || !(r.x1 > r.x0) || !(r.y1 > r.y0))
      return fail("footprint[" + std::to_string(i) + "]: must have x1 > x0 and y1 > y0");
  }
  const std::vector<FloorRect> plan = Plan();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const BoxObstacle& o = obstacles[i];
    const std::string name = "obstacles[" + std::to_string(i) + "]";
    if (!o.size.allFinite() || !o.center_xy.allFinite() || !(o.size.minCoeff() >= 0) ||
        !(o.size.z() > 0) || !(o.size.x() > 0 || o.size.y() > 0))
      return fail(name +
                  ": size and centre must be finite, the size positive (one horizontal "
                  "extent may be 0 for a thin screen)");
    const Box3 b = o.Bounds();
    bool inside = false;
    for (const FloorRect& r : plan)
      inside |=
          b.min().x() > r.x0 && b.min().y() > r.y0 && b.max().x() < r.x1 && b.max().y() < r.y1;
    if (!inside) return fail(name + ": must stand inside the room without touching a wall");
    if (!(b.max().z() < size.z())) return fail(name + ": must be lower than the ceiling");
    for (std::size_t j = 0; j < i; ++j) {
      const Box3 c = obstacles[j].Bounds();
      const bool apart = b.min().x() > c.max().x() || c.min().x() > b.max().x() ||
                         b.min().y() > c.max().y() || c.min().y() > b.max().y();
      if (!apart) return fail(name + ": overlaps or touches obstacles[" + std::to_string(j) + "]");
    }
  }
  return true;
}

BoxRoom PaperRoom() {
  BoxRoom room;
  room.size = Vec3(7.0, 7.0, 3.0);
  room.obstacles.push_back({Eigen::Vector2d(3.5, 3.5), Vec3(1.6, 0.8, 2.0), "furniture"});
  return room;
}

std::optional<BoxRoom> BuiltinRoom(const std::string& name) {
  if (name == "paper") return PaperRoom();
  if (name == "paper-screen") {  // the paper room with a thin screen in place of the box
    BoxRoom room = PaperRoom();
    room.obstacles[0].size = Vec3(1.6, 0.0, 2.0);
    room.obstacles[0].material = "wood";
    return room;
  }
  if (name == "l-corridor") {  // 2 m wide corridors, 8 m legs, turning at (6..8, 0..2)
    BoxRoom room;
    room.size = Vec3(8, 8, 3);
    room.footprint = {{0, 0, 8, 2}, {6, 0, 8, 8}};
    return room;
  }
  if (name == "two-rooms") {  // two 4 x 5 m rooms, a 0.2 m wall, a 1 m full-height doorway
    BoxRoom room;
    room.size = Vec3(8.2, 5, 3);
    room.footprint = {{0, 0, 4, 5}, {4.2, 0, 8.2, 5}, {4, 2, 4.2, 3}};
    return room;
  }
  if (name == "cluttered") {  // an 8 x 6 m lab with a cabinet, two desks and a shelf
    BoxRoom room;
    room.size = Vec3(8, 6, 3);
    room.obstacles = {{Eigen::Vector2d(2.0, 4.5), Vec3(1.2, 0.6, 1.9), "wood"},
                      {Eigen::Vector2d(4.0, 2.5), Vec3(1.6, 0.8, 0.75), "wood"},
                      {Eigen::Vector2d(6.0, 4.0), Vec3(1.6, 0.8, 0.75), "wood"},
                      {Eigen::Vector2d(6.5, 1.2), Vec3(0.4, 1.6, 2.2), "furniture"}};
    return room;
  }
  return std::nullopt;
}

std::vector<std::string> BuiltinRoomNames() {
  return {"paper", "paper-screen", "l-corridor", "two-rooms", "cluttered"};
}

bool ReconstructionOptions::IsValid(std::string* error) const {
  // Named as in a scenario's localizer_mesh.
  const OptionCheck c(error);
  return c.Positive("grid_m", grid_m) && c.NonNegative("jitter_m", jitter_m) &&
         c.NonNegative("holes", holes) && c.NonNegative("hole_radius_m", hole_radius_m);
}

namespace {

// Cut positions of `cuts` that lie within [lo, hi], with lo and hi themselves.
std::vector<double> CutsWithin(const std::vector<double>& cuts, double lo, double hi) {
  std::vector<double> out{lo, hi};
  for (double c : cuts)
    if (c > lo && c < hi) out.push_back(c);
  std::sort(out.begin(), out.end());
  return out;
}

// Adds an axis-aligned face at coordinate `value` of axis `fixed` whose normal points along
// `normal_sign` · e_fixed. The face spans the cut lists `u_cuts` (axis (fixed+1)%3) and `v_cuts`
// (axis (fixed+2)%3); each span between cuts is split uniformly into cells no larger than
// `max_cell`, so two faces sharing a span share its vertices. Cells for which `skip` is true
// (by their centre) are left out.
template <typename Skip>
void AddFace(Mesh* mesh, int fixed, double value, int normal_sign,
             const std::vector<double>& u_cuts, const std::vector<double>& v_cuts, double max_cell,
             int material, Skip skip) {
  const int ua = (fixed + 1) % 3, va = (fixed + 2) % 3;
  auto point = [&](double u, double v) {
    Vec3 p;
    p[fixed] = value;
    p[ua] = u;
    p[va] = v;
    return p;
  };
  auto subdivide = [&](const std::vector<double>& cuts) {
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double len = cuts[i + 1] - cuts[i];
      const int n = std::max(1, static_cast<int>(std::ceil(len / max_cell - 1e-9)));
      for (int k = 0; k < n; ++k) out.push_back(cuts[i] + len * k / n);
    }
    out.push_back(cuts.back());
    return out;
  };
  const std::vector<double> us = subdivide(u_cuts), vs = subdivide(v_cuts);
  // e_ua × e_va = e_fixed, so (u, v) counter-clockwise faces +e_fixed.
  const bool flip = normal_sign < 0;
  for (std::size_t i = 0; i + 1 < us.size(); ++i)
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      if (skip(point(0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1])))) continue;
      const int base = static_cast<int>(mesh->vertices.size());
      mesh->vertices.push_back(point(us[i], vs[j]));
      mesh->vertices.push_back(point(us[i + 1], vs[j]));
      mesh->vertices.push_back(point(us[i + 1], vs[j + 1]));
      mesh->vertices.push_back(point(us[i], vs[j + 1]));
      std::array<int, 3> t0{base, base + 1, base + 2}, t1{base, base + 2, base + 3};
      if (flip) {
        std::swap(t0[1], t0[2]);
        std::swap(t1[1], t1[2]);
      }
      mesh->triangles.push_back(t0);
      mesh->triangles.push_back(t1);
      mesh->material.push_back(material);
      mesh->material.push_back(material);
    }
}

int MaterialId(Mesh* mesh, const std::string& name) {
  auto it = std::find(mesh->material_names.begin(), mesh->material_names.end(), name);
  if (it != mesh->material_names.end()) return static_cast<int>(it - mesh->material_names.begin());
  mesh->material_names.push_back(name);
  return static_cast<int>(mesh->material_names.size()) - 1;
}

Mesh BuildTessellated(const BoxRoom& room, double max_cell) {
  std::string why;
  if (!room.IsValid(&why)) throw InputError("room: " + why);
  const Vec3& S = room.size;
  const std::vector<FloorRect> plan = room.Plan();
  std::vector<double> xs, ys;
  for (const FloorRect& r : plan) {
    xs.insert(xs.end(), {r.x0, r.x1});
    ys.insert(ys.end(), {r.y0, r.y1});
  }
  for (const BoxObstacle& o : room.obstacles) {
    const Box3 b = o.Bounds();
    xs.insert(xs.end(), {b.min().x(), b.max().x()});
    ys.insert(ys.end(), {b.min().y(), b.max().y()});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());

  Mesh mesh;
  const int floor = MaterialId(&mesh, room.floor_material);
  const int wall = MaterialId(&mesh, room.wall_material);
  const int ceiling = MaterialId(&mesh, room.ceiling_material);
  auto none = [](const Vec3&) { return false; };
  auto outside = [&](const Vec3& p) { return !room.InPlan(p.x(), p.y()); };
  auto under_obstacle = [&](const Vec3& p) {
    if (outside(p)) return true;
    for (const BoxObstacle& o : room.obstacles) {
      const Box3 b = o.Bounds();
      if (p.x() > b.min().x() && p.x() < b.max().x() && p.y() > b.min().y() && p.y() < b.max().y())
        return true;
    }
    return false;
  };
  const std::vector<double> zs{0.0, S.z()};
  // Axis 2 (z) faces span (x, y); axis 0 (x) faces span (y, z); axis 1 (y) faces span (z, x).
  AddFace(&mesh, 2, 0.0, +1, xs, ys, max_cell, floor, under_obstacle);
  AddFace(&mesh, 2, S.z(), -1, xs, ys, max_cell, ceiling, outside);
  // Walls: on every cell edge between the plan and the outside, facing into the plan. Each
  // wall piece spans one cell edge, so it shares its vertices with the floor and ceiling cells.
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      if (!room.InPlan(cx, cy)) continue;
      const double dx = 0.5 * (xs[i + 1] - xs[i]) + 1e-6, dy = 0.5 * (ys[j + 1] - ys[j]) + 1e-6;
      if (!room.InPlan(cx - dx, cy))
        AddFace(&mesh, 0, xs[i], +1, {ys[j], ys[j + 1]}, zs, max_cell, wall, none);
      if (!room.InPlan(cx + dx, cy))
        AddFace(&mesh, 0, xs[i + 1], -1, {ys[j], ys[j + 1]}, zs, max_cell, wall, none);
      if (!room.InPlan(cx, cy - dy))
        AddFace(&mesh, 1, ys[j], +1, zs, {xs[i], xs[i + 1]}, max_cell, wall, none);
      if (!room.InPlan(cx, cy + dy))
        AddFace(&mesh, 1, ys[j + 1], -1, zs, {xs[i], xs[i + 1]}, max_cell, wall, none);
    }
  for (const BoxObstacle& o : room.obstacles) {
    const Box3 b = o.Bounds();
    const int m = MaterialId(&mesh, o.material);
    const auto bx = CutsWithin(xs, b.min().x(), b.max().x());
    const auto by = CutsWithin(ys, b.min().y(), b.max().y());
    const std::vector<double> bz{0.0, b.max().z()};
    if (o.IsScreen()) {  // both sides of one rectangle
      if (o.size.x() == 0) {
        AddFace(&mesh, 0, b.min().x(), -1, by, bz, max_cell, m, none);
        AddFace(&mesh, 0, b.min().x(), +1, by, bz, max_cell, m, none);
      } else {
        AddFace(&mesh, 1, b.min().y(), -1, bz, bx, max_cell, m, none);
        AddFace(&mesh, 1, b.min().y(), +1, bz, bx, max_cell, m, none);
      }
      continue;
    }
    AddFace(&mesh, 2, b.max().z(), +1, bx, by, max_cell, m, none);
    AddFace(&mesh, 0, b.min().x(), -1, by, bz, max_cell, m, none);
    AddFace(&mesh, 0, b.max().x(), +1, by, bz, max_cell, m, none);
    AddFace(&mesh, 1, b.min().y(), -1, bz, bx, max_cell, m, none);
    AddFace(&mesh, 1, b.max().y(), +1, bz, bx, max_cell, m, none);
  }
  // Shared corners are exact copies, so a tiny tolerance welds them.
  CleanMesh(&mesh, {.weld_tolerance_m = 1e-9});
  return mesh;
}

}  // namespace

Mesh BuildRoomMesh(const BoxRoom& room) {
  return BuildTessellated(room, std::numeric_limits<double>::infinity());
}

Mesh BuildReconstructedRoomMesh(const BoxRoom& room, const ReconstructionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("reconstruction: " + why);
  Mesh mesh = BuildTessellated(room, options.grid_m);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> jitter(0.0, options.jitter_m);
  if (options.jitter_m > 0)
    for (Vec3& v : mesh.vertices) v += DrawVec3(jitter, rng);
  if (options.holes > 0) {
    std::uniform_int_distribution<std::size_t> pick(0, mesh.NumTriangles() - 1);
    std::set<std::size_t> drop;
    for (int h = 0; h < options.holes; ++h) {
      const Vec3 centre = mesh.Centroid(pick(rng));
      for (std::size_t t = 0; t < mesh.NumTriangles(); ++t)
        if ((mesh.Centroid(t) - centre).norm() <= options.hole_radius_m) drop.insert(t);
    }
    Mesh kept;
    kept.vertices = mesh.vertices;
    kept.material_names = mesh.material_names;
    for (std::size_t t = 0; t < mesh.NumTriangles(); ++t)
      if (!drop.count(t)) {
        kept.triangles.push_back(mesh.triangles[t]);
        kept.material.push_back(mesh.material[t]);
      }
    mesh = std::move(kept);
  }
  CleanMesh(&mesh, {.weld_tolerance_m = 0.0});
  return mesh;
}

}  // namespace diffloc
