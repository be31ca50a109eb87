#include "core/normal_orientation.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "core/ray_caster.h"

namespace diffloc {
namespace {

// True when directed edge a→b appears in triangle `tri` in that order.
bool HasDirectedEdge(const std::array<int, 3>& tri, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == a && tri[(k + 1) % 3] == b) return true;
  return false;
}

// Unit directions spread evenly over the sphere (Fibonacci lattice): fixed, so the vote is
// deterministic.
Vec3 FibonacciDirection(int i, int count) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - 2.0 * (i + 0.5) / count;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(golden * i), r * std::sin(golden * i), z};
}

}  // namespace

std::optional<AirPoint> FindAirPoint(const Mesh& mesh, const RayCaster& caster) {
  if (mesh.Empty()) return std::nullopt;
  // The grid spans the bounds and a fifth of their size beyond each side, so that some
  // candidates lie outside a lone obstacle.
  const Box3 tight = mesh.Bounds();
  const Box3 bounds(tight.min() - 0.2 * tight.sizes(), tight.max() + 0.2 * tight.sizes());
  const Vec3 size = bounds.sizes();
  constexpr int kGrid = 11, kRays = 14, kMaxCrossings = 256;
  constexpr double kMinRoomClearance = 0.5;  // m
  // Fixed directions, tilted off the axes so that they do not run along a room's walls.
  std::vector<Vec3> directions;
  for (int i = 0; i < kRays; ++i) directions.push_back(FibonacciDirection(i, kRays));
  struct Best {
    double clearance = -1;
    Vec3 point = Vec3::Zero();
  } enclosed, outside;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j)
      for (int k = 0; k < kGrid; ++k) {
        const Vec3 p =
            bounds.min() + Vec3((i + 0.5) / kGrid * size.x(), (j + 0.5) / kGrid * size.y(),
                                (k + 0.5) / kGrid * size.z());
        int odd = 0, escaped = 0;
        double clearance = std::numeric_limits<double>::infinity();
        for (const Vec3& d : directions) {
          int crossings = 0;
          double t = 0;
          while (crossings < kMaxCrossings) {
            const auto hit = caster.ClosestHit({p, d, t + 1e-5});
            if (!hit) break;
            if (crossings == 0) clearance = std::min(clearance, hit->distance);
            ++crossings;
            t = hit->distance;
          }
          odd += crossings % 2;
          escaped += crossings == 0;
        }
        // A room holds a robot: air whose every point is within kMinRoomClearance of a surface
        // is the inside of an obstacle (a lone closed box), not a room.
        if (odd >= kRays - 2 && clearance >= kMinRoomClearance && clearance > enclosed.clearance)
          enclosed = {clearance, p};
        // Outside every surface: every ray crosses an even number of them, and some escape.
        if (kRays - odd >= kRays - 2 && escaped >= 3) {
          // The one nearest the middle of the mesh is kept.
          const double margin = (p - tight.center()).cwiseAbs().maxCoeff();
          if (outside.clearance < 0 || margin < outside.clearance) outside = {margin, p};
        }
      }
  if (enclosed.clearance > 0) return AirPoint{enclosed.point, false};
  if (outside.clearance >= 0) return AirPoint{outside.point, true};
  return std::nullopt;
}

NormalOrientationSummary OrientNormalsIntoAir(Mesh* mesh, const NormalOrientationOptions& options) {
  NormalOrientationSummary summary;
  if (mesh->Empty()) return summary;
  const MeshTopology topo = BuildTopology(*mesh);
  summary.components = topo.num_components;

  // 1. Consistent winding per component: breadth-first over manifold edges, flipping a
  // neighbour whose shared edge runs the same way as ours.
  std::vector<std::vector<int>> triangle_edges(mesh->NumTriangles());
  for (std::size_t e = 0; e < topo.edges.size(); ++e)
    if (topo.edges[e].IsManifold())
      for (int t : topo.edges[e].triangles) triangle_edges[t].push_back(static_cast<int>(e));
  std::vector<char> visited(mesh->NumTriangles(), 0);
  std::vector<char> flipped(mesh->NumTriangles(), 0);
  for (std::size_t seed = 0; seed < mesh->NumTriangles(); ++seed) {
    if (visited[seed]) continue;
    std::queue<int> queue;
    queue.push(static_cast<int>(seed));
    visited[seed] = 1;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop();
      for (int e : triangle_edges[t]) {
        const MeshEdge& edge = topo.edges[e];
        const int u = edge.triangles[0] == t ? edge.triangles[1] : edge.triangles[0];
        const bool t_forward = HasDirectedEdge(mesh->triangles[t], edge.v0, edge.v1);
        const bool u_forward = HasDirectedEdge(mesh->triangles[u], edge.v0, edge.v1);
        if (visited[u]) {
          if (t_forward == u_forward) ++summary.inconsistent_edges;
          continue;
        }
        if (t_forward == u_forward) {
          mesh->Flip(u);
          flipped[u] ^= 1;
        }
        visited[u] = 1;
        queue.push(u);
      }
    }
  }
  summary.inconsistent_edges /= 2;  // each conflicting edge is seen from both sides at most

  // 2. Per-component orientation into the air, seen from the interior point (given or found).
  RayCaster caster(*mesh);
  std::optional<Vec3> interior_point = options.interior_point;
  bool free_space = false;
  if (!interior_point)
    if (const std::optional<AirPoint> air = FindAirPoint(*mesh, caster)) {
      interior_point = air->point;
      free_space = air->free_space;
      summary.chosen_interior = air->point;
      summary.free_space = air->free_space;
    }
  const Vec3 interior = interior_point.value_or(mesh->Bounds().center());
  // Per closed component: signed volume (divergence theorem, ×6) and winding number about the
  // interior point (sum of signed solid angles / 4π, Van Oosterom–Strackee): with outward
  // winding the volume is positive, and the winding number is +1 inside and 0 outside.
  std::vector<double> signed_volume(topo.num_components, 0.0);
  std::vector<double> winding(topo.num_components, 0.0);
  for (std::size_t t = 0; t < mesh->NumTriangles(); ++t) {
    const Vec3 a = mesh->Vertex(t, 0) - interior, b = mesh->Vertex(t, 1) - interior,
               c = mesh->Vertex(t, 2) - interior;
    const double triple = a.dot(b.cross(c));
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double denom = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    signed_volume[topo.component[t]] += triple;
    winding[topo.component[t]] += 2.0 * std::atan2(triple, denom) / (4.0 * std::numbers::pi);
  }

  // Ray votes for open components: a hit whose normal faces the ray origin is a vote for keeping
  // the component as it is.
  std::vector<double> vote(topo.num_components, 0.0);
  std::vector<int> hits(topo.num_components, 0);
  {
    for (int i = 0; i < options.num_vote_rays; ++i) {
      const Vec3 d = FibonacciDirection(i, options.num_vote_rays);
      if (auto hit = caster.ClosestHit({interior, d})) {
        const int c = topo.component[hit->triangle];
        vote[c] += mesh->normals[hit->triangle].dot(d) < 0 ? 1.0 : -1.0;
        ++hits[c];
      }
    }
  }

  std::vector<Box3> bounds(topo.num_components);
  // Each component's triangles, once: a scan has thousands of small components, and a pass over
  // every triangle per component was quadratic (79 s for 2 M triangles).
  std::vector<std::vector<int>> members(topo.num_components);
  for (std::size_t t = 0; t < mesh->NumTriangles(); ++t) {
    members[topo.component[t]].push_back(static_cast<int>(t));
    for (int k = 0; k < 3; ++k) bounds[topo.component[t]].extend(mesh->Vertex(t, k));
  }
  int largest_closed = -1;
  for (int c = 0; c < topo.num_components; ++c)
    if (topo.component_closed[c] &&
        (largest_closed < 0 || bounds[c].volume() > bounds[largest_closed].volume()))
      largest_closed = c;

  for (int c = 0; c < topo.num_components; ++c) {
    bool flip = false;
    if (topo.component_closed[c]) {
      ++summary.closed_components;
      // A shell must face inwards, an obstacle outwards. With an interior point, the shell is a
      // component that encloses it; without one, the component with the largest bounds.
      // In free space nothing is a shell.
      const bool encloses = free_space       ? false
                            : interior_point ? std::abs(winding[c]) > 0.5
                                             : c == largest_closed;
      flip = encloses ? signed_volume[c] > 0 : signed_volume[c] < 0;
    } else if (hits[c] > 0 && vote[c] != 0) {
      flip = vote[c] < 0;
    } else {
      double facing = 0;
      for (int t : members[c])
        facing += mesh->Area(t) * mesh->normals[t].dot((interior - mesh->Centroid(t)).normalized());
      flip = facing < 0;
    }
    if (flip)
      for (int t : members[c]) {
        mesh->Flip(t);
        flipped[t] ^= 1;
      }
  }
  for (char f : flipped) summary.flipped_triangles += f;
  return summary;
}

}  // namespace diffloc
