#include "core/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_map>

namespace diffloc {

Box3 Mesh::Bounds() const {
  Box3 box;  // Eigen's default box is empty.
  for (const auto& tri : triangles)
    for (int v : tri) box.extend(vertices[v]);
  return box;
}

double Mesh::Area(std::size_t t) const {
  return 0.5 * (Vertex(t, 1) - Vertex(t, 0)).cross(Vertex(t, 2) - Vertex(t, 0)).norm();
}

Vec3 Mesh::Centroid(std::size_t t) const {
  return (Vertex(t, 0) + Vertex(t, 1) + Vertex(t, 2)) / 3.0;
}

void Mesh::ComputeNormals() {
  normals.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Vec3 n = (Vertex(t, 1) - Vertex(t, 0)).cross(Vertex(t, 2) - Vertex(t, 0));
    const double len = n.norm();
    normals[t] = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }
}

void Mesh::Flip(std::size_t t) {
  std::swap(triangles[t][1], triangles[t][2]);
  if (t < normals.size()) normals[t] = -normals[t];
}

void Mesh::Append(const Mesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (std::size_t t = 0; t < other.triangles.size(); ++t) {
    const auto& tri = other.triangles[t];
    triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    normals.push_back(t < other.normals.size() ? other.normals[t] : Vec3::Zero());
    const std::string& name =
        other.material_names.empty()
            ? std::string("default")
            : other.material_names[other.material.empty() ? 0 : other.material[t]];
    auto it = std::find(material_names.begin(), material_names.end(), name);
    if (it == material_names.end()) {
      material_names.push_back(name);
      it = material_names.end() - 1;
    }
    material.push_back(static_cast<int>(it - material_names.begin()));
  }
}

namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return static_cast<std::size_t>(k.x * 73856093 ^ k.y * 19349663 ^ k.z * 83492791);
  }
};

// Maps every vertex to the first earlier vertex within `tol` (a hash grid of cell size `tol`,
// searching the 27 neighbouring cells), so that welding is deterministic and O(n).
std::vector<int> WeldMap(const std::vector<Vec3>& vertices, double tol) {
  std::vector<int> map(vertices.size());
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  const double inv = tol > 0 ? 1.0 / tol : 0.0;
  auto cell = [&](const Vec3& p) {
    return CellKey{static_cast<std::int64_t>(std::floor(p.x() * inv)),
                   static_cast<std::int64_t>(std::floor(p.y() * inv)),
                   static_cast<std::int64_t>(std::floor(p.z() * inv))};
  };
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    map[i] = static_cast<int>(i);
    if (tol <= 0) continue;
    const CellKey c = cell(vertices[i]);
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dz = -1; dz <= 1 && !found; ++dz) {
          auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if ((vertices[j] - vertices[i]).norm() <= tol) {
              map[i] = j;
              found = true;
              break;
            }
          }
        }
    if (!found) grid[c].push_back(static_cast<int>(i));
  }
  return map;
}

}  // namespace

MeshCleanSummary CleanMesh(Mesh* mesh, const MeshCleanOptions& options) {
  MeshCleanSummary summary;
  summary.vertices_in = mesh->vertices.size();
  if (mesh->material_names.empty()) mesh->material_names.push_back("default");
  mesh->material.resize(mesh->triangles.size(), 0);

  const std::vector<int> weld = WeldMap(mesh->vertices, options.weld_tolerance_m);
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> material;
  // A triangle listed twice with the same winding is kept once. The same three vertices with the
  // opposite winding are kept: together they are a zero-thickness, two-sided surface (a screen).
  std::set<std::array<int, 3>> seen;
  for (std::size_t t = 0; t < mesh->triangles.size(); ++t) {
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) tri[k] = weld[mesh->triangles[t][k]];
    const Vec3& a = mesh->vertices[tri[0]];
    const double area = 0.5 * (mesh->vertices[tri[1]] - a).cross(mesh->vertices[tri[2]] - a).norm();
    std::array<int, 3> sorted = tri;
    std::rotate(sorted.begin(), std::min_element(sorted.begin(), sorted.end()), sorted.end());
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
        !(area > options.min_triangle_area_m2) || !seen.insert(sorted).second) {
      ++summary.degenerate_triangles_dropped;
      continue;
    }
    triangles.push_back(tri);
    material.push_back(mesh->material[t]);
  }

  // Compact the vertex array to the vertices still in use, in first-use order.
  std::vector<int> remap(mesh->vertices.size(), -1);
  std::vector<Vec3> vertices;
  for (auto& tri : triangles)
    for (int& v : tri) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(vertices.size());
        vertices.push_back(mesh->vertices[v]);
      }
      v = remap[v];
    }
  mesh->vertices = std::move(vertices);
  mesh->triangles = std::move(triangles);
  mesh->material = std::move(material);
  mesh->ComputeNormals();
  summary.vertices_out = mesh->vertices.size();
  return summary;
}

}  // namespace diffloc
