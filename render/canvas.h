// diffloc::render — an offscreen OpenGL canvas through OSMesa (no display needed, as in CI):
// geometry drawn supersampled and box-filtered down for antialiased edges (DESIGN §13).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/mesh.h"
#include "render/image.h"

namespace diffloc::render {

// A colour with opacity.
struct Rgba {
  Rgb rgb;
  double alpha = 1.0;
};

class Canvas {
 public:
  // width × height final pixels, drawn at `supersample` times that in each direction (reduced
  // so that the buffer stays within 4096 pixels a side). Throws InputError when OSMesa cannot
  // make a context.
  Canvas(int width, int height, Rgb background = palette::kWhite, int supersample = 3);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Plot mode: coordinates are final-image pixels, x right, y down; no depth test.
  void Begin2D();
  // Scene mode: world points through `clip_from_world` (projection × view); depth test on.
  void Begin3D(const Eigen::Matrix4d& clip_from_world);

  // Segments a0-a1, b0-b1, … (pairs of points); in plot mode `width_px` thick quads with
  // round-free butt ends, in scene mode GL lines of that width.
  void Segments(const std::vector<Vec3>& pairs, Rgba colour, double width_px);
  // A connected line through the points.
  void Polyline(const std::vector<Vec3>& points, Rgba colour, double width_px);
  // Filled triangles (three points each), one colour per triangle.
  void Triangles(const std::vector<Vec3>& corners, const std::vector<Rgba>& colours);
  // Plot mode: a filled axis-aligned rectangle and filled discs.
  void Rectangle(double x0, double y0, double x1, double y1, Rgba colour);
  void Disc(double x, double y, double radius_px, Rgba colour);

  // The picture so far, filtered down to width × height.
  Image Read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  bool scene_ = false;
};

}  // namespace diffloc::render
