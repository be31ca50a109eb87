// diffloc::render — a room and what the localizer made of it, drawn offscreen: the mesh cut open
// (faces whose air side looks away from the camera — the ceiling, the near walls — left out),
// obstacles shaded, wedges highlighted, one window's ray-path trees by kind, the particle cloud,
// the array, the true source and its track, the estimates (DESIGN §13).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/backward_tracer.h"
#include "core/mesh.h"
#include "render/image.h"
#include "render/text.h"

namespace diffloc::render {

// A camera: world points to clip space (projection × view) and on to pixels of a width × height
// image (x right, y down). Both cameras keep a column on the right for the legend, so that it
// never covers the room.
struct Camera {
  Eigen::Matrix4d clip_from_world = Eigen::Matrix4d::Identity();
  Vec3 eye = Vec3::Zero();  // for perspective cameras; orthographic ones look along `forward`
  Vec3 forward = -Vec3::UnitZ();
  bool orthographic = true;
  int width = 0, height = 0;
  double legend_left_px = 0;  // where the legend's column starts; the scene lies left of it
  // A top view's fitted box: RenderScene draws metre axes along its lower and left sides.
  std::optional<Box3> metre_axes;

  // The pixel a point lands on, or nullopt behind the camera.
  std::optional<Eigen::Vector2d> Project(const Vec3& p) const;
  // Whether a face with air-side normal n at point p faces the camera.
  bool Faces(const Vec3& p, const Vec3& n) const;

  // Looking straight down on `bounds`, x right and y up on the image, the box fitted with equal
  // scales between the title strip, the axes' labels and the legend's column.
  static Camera TopView(const Box3& bounds, int width, int height);
  // From above a corner of `bounds` (the one at min x, min y), looking at its centre.
  static Camera Perspective(const Box3& bounds, int width, int height);
};

// What a scene shows. Each part is optional; the legend lists only the parts present.
struct SceneContent {
  const Mesh* mesh = nullptr;  // normals into the air
  std::vector<Wedge> wedges;
  std::vector<RayPathTree> trees;  // one window's, coloured by ray kind
  std::vector<Vec3> particles;
  // The paths of the moving sources (one polyline each), may be empty.
  std::vector<std::vector<Vec3>> source_tracks;
  std::vector<Vec3> array_track;  // the array's path (a moving robot), may be empty
  std::optional<Vec3> source, array;
  std::vector<Vec3> other_sources;  // further true sources, drawn as `source` is
  std::vector<Vec3> estimates;
  // Parallel to `estimates` when not empty: each estimate's track id (several sources). The
  // estimates are then coloured per track (kTrackColours, cycling) and the legend names each.
  std::vector<int> estimate_tracks;
  std::string title;
};

Rgb RayColour(RayKind kind);

Image RenderScene(const SceneContent& content, const Camera& camera, const Font& font);

}  // namespace diffloc::render
