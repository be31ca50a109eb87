#include "render/canvas.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace diffloc::render {

struct Canvas::Impl {
  OSMesaContext context = nullptr;
  std::vector<GLubyte> buffer;  // RGBA, bottom row first (OSMesa's default)
  int scale = 1;
  int w = 0, h = 0;  // the supersampled size
  Rgb background;
};

namespace {
void Colour(const Rgba& c) {
  glColor4d(c.rgb.r / 255.0, c.rgb.g / 255.0, c.rgb.b / 255.0, c.alpha);
}
}  // namespace

Canvas::Canvas(int width, int height, Rgb background, int supersample)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                     ": each side must be in [16, 8192] pixels");
  int s = std::max(1, supersample);
  while (s > 1 && (width * s > 4096 || height * s > 4096)) --s;
  impl_->scale = s;
  impl_->w = width * s;
  impl_->h = height * s;
  impl_->background = background;
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->context) throw InputError("OSMesa could not create an offscreen OpenGL context");
  impl_->buffer.assign(static_cast<std::size_t>(impl_->w) * impl_->h * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->w,
                         impl_->h)) {
    OSMesaDestroyContext(impl_->context);
    throw InputError("OSMesa could not make its context current");
  }
  glViewport(0, 0, impl_->w, impl_->h);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  Begin2D();
}

Canvas::~Canvas() { OSMesaDestroyContext(impl_->context); }

void Canvas::Begin2D() {
  OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->w, impl_->h);
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width_, height_, 0, -1, 1);  // final pixels, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  scene_ = false;
}

void Canvas::Begin3D(const Eigen::Matrix4d& clip_from_world) {
  OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->w, impl_->h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glClear(GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(clip_from_world.data());  // column-major, as GL wants
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  scene_ = true;
}

void Canvas::Segments(const std::vector<Vec3>& pairs, Rgba colour, double width_px) {
  Colour(colour);
  if (scene_) {
    glLineWidth(static_cast<float>(std::max(1.0, width_px * impl_->scale)));
    glBegin(GL_LINES);
    for (const Vec3& p : pairs) glVertex3d(p.x(), p.y(), p.z());
    glEnd();
    return;
  }
  glBegin(GL_TRIANGLES);
  for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
    const Eigen::Vector2d a = pairs[i].head<2>(), b = pairs[i + 1].head<2>();
    Eigen::Vector2d d = b - a;
    if (d.norm() < 1e-12) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized() * (0.5 * width_px);
    const Eigen::Vector2d q[4] = {a + n, a - n, b - n, b + n};
    for (int k : {0, 1, 2, 0, 2, 3}) glVertex2d(q[k].x(), q[k].y());
  }
  glEnd();
}

void Canvas::Polyline(const std::vector<Vec3>& points, Rgba colour, double width_px) {
  std::vector<Vec3> pairs;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    pairs.push_back(points[i]);
    pairs.push_back(points[i + 1]);
  }
  Segments(pairs, colour, width_px);
  // Joints: a disc at each inner point so that thick lines do not show notches.
  if (!scene_ && width_px > 1.5)
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
      Disc(points[i].x(), points[i].y(), 0.5 * width_px, colour);
}

void Canvas::Triangles(const std::vector<Vec3>& corners, const std::vector<Rgba>& colours) {
  glBegin(GL_TRIANGLES);
  for (std::size_t t = 0; 3 * t + 2 < corners.size(); ++t) {
    Colour(colours[std::min(t, colours.size() - 1)]);
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = corners[3 * t + k];
      glVertex3d(p.x(), p.y(), p.z());
    }
  }
  glEnd();
}

void Canvas::Rectangle(double x0, double y0, double x1, double y1, Rgba colour) {
  Colour(colour);
  glBegin(GL_TRIANGLES);
  for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}})
    glVertex2d(x, y);
  glEnd();
}

void Canvas::Disc(double x, double y, double radius_px, Rgba colour) {
  Colour(colour);
  const int n = 32;
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * (i + 1) / n;
    glVertex2d(x, y);
    glVertex2d(x + radius_px * std::cos(a0), y + radius_px * std::sin(a0));
    glVertex2d(x + radius_px * std::cos(a1), y + radius_px * std::sin(a1));
  }
  glEnd();
}

Image Canvas::Read() const {
  OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->w, impl_->h);
  glFinish();
  const int s = impl_->scale;
  Image out(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      int r = 0, g = 0, b = 0;
      for (int dy = 0; dy < s; ++dy)
        for (int dx = 0; dx < s; ++dx) {
          const int row = impl_->h - 1 - (y * s + dy);  // the buffer's bottom row comes first
          const GLubyte* p =
              &impl_->buffer[(static_cast<std::size_t>(row) * impl_->w + x * s + dx) * 4];
          r += p[0];
          g += p[1];
          b += p[2];
        }
      const int n = s * s;
      out.Set(
          x, y,
          {static_cast<std::uint8_t>((r + n / 2) / n), static_cast<std::uint8_t>((g + n / 2) / n),
           static_cast<std::uint8_t>((b + n / 2) / n)});
    }
  return out;
}

}  // namespace diffloc::render
