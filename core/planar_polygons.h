// diffloc: the planar polygons of a mesh, the reflectors of the image-source method (DESIGN §6.1).
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"

namespace diffloc {

// Adjacent coplanar triangles merged into one reflector; its plane is normal · x = offset, with
// the normal pointing into the air.
struct PlanarPolygon {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0;
  std::vector<int> triangles;
  int material = 0;  // index into the mesh's material_names (of the first triangle)
  double area = 0;

  double SignedDistance(const Vec3& p) const { return normal.dot(p) - offset; }
};

struct PlanarPolygonOptions {
  double angle_tolerance_rad = 1e-6;  // normals this close count as parallel
  double offset_tolerance_m = 1e-6;   // and planes this close as the same
  double min_area_m2 = 0.05;          // smaller polygons are left out as reflectors
};

// Groups triangles into planar polygons across manifold edges (exact planes: neighbours whose
// normals and planes agree within the tolerances). Deterministic order.
std::vector<PlanarPolygon> MergeCoplanarTriangles(const Mesh& mesh,
                                                  const PlanarPolygonOptions& options = {});

// Planar regions of a noisy mesh (a reconstruction, a scan): each region grows from its largest
// free triangle across manifold edges to triangles that lie on the region's running plane: all
// three vertices within offset_tolerance_m of it, or the normal within angle_tolerance_rad of the
// running area-weighted mean normal and the centroid within offset_tolerance_m (a small jittered
// triangle's normal can be far off while its vertices are not). Each region's plane is the
// area-weighted fit (mean normal, through the area-weighted centroid). Regions smaller than
// min_area_m2 are dropped; their triangles join a neighbouring region whose plane they lie on
// (within the offset tolerance). Deterministic order.
std::vector<PlanarPolygon> FitPlanarRegions(const Mesh& mesh, const PlanarPolygonOptions& options);

// True when p (on or near the plane) lies inside one of the polygon's triangles, within `tol`
// metres measured in the plane.
bool PolygonContains(const Mesh& mesh, const PlanarPolygon& polygon, const Vec3& p,
                     double tol = 1e-9);

}  // namespace diffloc
