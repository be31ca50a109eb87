#include "render/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/canvas.h"

namespace diffloc::render {

std::optional<Eigen::Vector2d> Camera::Project(const Vec3& p) const {
  const Eigen::Vector4d c = clip_from_world * p.homogeneous();
  if (c.w() <= 1e-9) return std::nullopt;
  const double x = c.x() / c.w(), y = c.y() / c.w();
  return Eigen::Vector2d((x + 1) * 0.5 * width, (1 - y) * 0.5 * height);
}

bool Camera::Faces(const Vec3& p, const Vec3& n) const {
  const Vec3 towards = orthographic ? Vec3(-forward) : Vec3(eye - p);
  return n.dot(towards) > 1e-9;
}

namespace {

// GL's orthographic projection of [l, r] × [b, t] × [−f, −n] in view space.
Eigen::Matrix4d Ortho(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

Eigen::Matrix4d LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized(), s = f.cross(up).normalized(), u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

}  // namespace

Camera Camera::TopView(const Box3& bounds, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.orthographic = true;
  c.forward = -Vec3::UnitZ();
  // Fit the box's x-y extent into the image below a title strip, keeping the aspect ratio.
  const double title = 0.09 * height;
  const Vec3 size = bounds.sizes(), centre = bounds.center();
  const double avail_w = 0.92 * width, avail_h = 0.90 * (height - title);
  const double scale = std::min(avail_w / size.x(), avail_h / size.y());  // pixels per metre
  const double half_w = 0.5 * width / scale, half_h = 0.5 * height / scale;
  const double cy = centre.y() + 0.5 * title / scale;  // shift the box down, under the title
  c.clip_from_world = Ortho(centre.x() - half_w, centre.x() + half_w, cy - half_h, cy + half_h,
                            -bounds.max().z() - 1, -bounds.min().z() + 1);
  return c;
}

Camera Camera::Perspective(const Box3& bounds, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.orthographic = false;
  const Vec3 size = bounds.sizes(), centre = bounds.center();
  const double radius = 0.5 * size.norm();
  c.eye = centre + Vec3(-0.9, -1.3, 1.1).normalized() * radius * 2.1;
  c.forward = (centre - c.eye).normalized();
  const double fovy = 42.0 * std::numbers::pi / 180.0, aspect = static_cast<double>(width) / height;
  const double n = 0.1, f = 10 * radius + 10, t = n * std::tan(fovy / 2), r = t * aspect;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = n / r;
  P(1, 1) = n / t;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = -1;
  c.clip_from_world = P * LookAt(c.eye, centre - Vec3(0, 0, 0.1 * size.z()), Vec3::UnitZ());
  return c;
}

Rgb RayColour(RayKind kind) {
  switch (kind) {
    case RayKind::kPrimary:
      return palette::kBlue;
    case RayKind::kReflection:
      return palette::kGreen;
    case RayKind::kDiffraction:
      return palette::kVermillion;
  }
  return palette::kBlack;
}

Image RenderScene(const SceneContent& content, const Camera& camera, const Font& font) {
  Canvas canvas(camera.width, camera.height);
  canvas.Begin3D(camera.clip_from_world);
  const double u = std::min(camera.width / 1600.0, camera.height / 1000.0);
  if (content.mesh) {
    const Mesh& mesh = *content.mesh;
    const Box3 box = mesh.Bounds();
    const Vec3 light = Vec3(0.3, -0.5, 0.8).normalized();
    std::vector<Vec3> corners;
    std::vector<Rgba> colours;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Vec3 c = mesh.Centroid(t);
      const Vec3& n = mesh.normals[t];
      if (!camera.Faces(c, n)) continue;  // the ceiling and near walls: the room cut open
      // The room's shell lies on its bounding box (within 0.1 m); anything else is an obstacle.
      bool shell = true;
      for (int k = 0; k < 3; ++k) {
        const Vec3& v = mesh.vertices[mesh.triangles[t][k]];
        const double d =
            std::min((v - box.min()).cwiseAbs().minCoeff(), (v - box.max()).cwiseAbs().minCoeff());
        shell &= d < 0.1;  // a reconstruction jitters its vertices by about 1 cm
      }
      const double shade = 0.55 + 0.45 * std::max(0.0, n.dot(light));
      const Rgb base = shell ? Rgb{236, 236, 236} : Rgb{150, 150, 160};
      auto s = [shade](std::uint8_t v) {
        return static_cast<std::uint8_t>(std::lround(v * shade));
      };
      for (int k = 0; k < 3; ++k) corners.push_back(mesh.vertices[mesh.triangles[t][k]]);
      colours.push_back({{s(base.r), s(base.g), s(base.b)}, 1.0});
    }
    canvas.Triangles(corners, colours);
  }
  // Wedges, then the trees' segments by kind (lifted a little towards the camera by the depth
  // test's LEQUAL: lines on a face stay visible).
  std::vector<Vec3> wedge_lines;
  for (const Wedge& w : content.wedges) {
    wedge_lines.push_back(w.a);
    wedge_lines.push_back(w.b);
  }
  canvas.Segments(wedge_lines, {palette::kBlack, 1.0}, 3.5 * u);
  for (RayKind kind : {RayKind::kPrimary, RayKind::kReflection, RayKind::kDiffraction}) {
    std::vector<Vec3> lines;
    for (const RayPathTree& tree : content.trees)
      for (const RaySegment& s : tree.segments)
        if (s.kind == kind) {
          lines.push_back(s.origin);
          lines.push_back(s.end);
        }
    canvas.Segments(lines, {RayColour(kind), 0.9}, 2.0 * u);
  }
  // Markers in image space, over everything.
  canvas.Begin2D();
  auto at = [&](const Vec3& p) { return camera.Project(p); };
  std::vector<Vec3> track;
  for (const Vec3& p : content.source_track)
    if (auto q = at(p)) track.push_back(Vec3(q->x(), q->y(), 0));
  if (track.size() > 1) canvas.Polyline(track, {palette::kOrange, 1.0}, 3.0 * u);
  for (const Vec3& p : content.particles)
    if (auto q = at(p)) canvas.Disc(q->x(), q->y(), 3.5 * u, {palette::kPurple, 0.8});
  for (const Vec3& p : content.estimates)
    if (auto q = at(p)) {
      canvas.Disc(q->x(), q->y(), 7 * u, {palette::kBlack, 1.0});
      canvas.Disc(q->x(), q->y(), 4.5 * u, {palette::kSkyBlue, 1.0});
    }
  if (content.array)
    if (auto q = at(*content.array)) {
      canvas.Rectangle(q->x() - 11 * u, q->y() - 11 * u, q->x() + 11 * u, q->y() + 11 * u,
                       {palette::kBlack, 1.0});
      canvas.Rectangle(q->x() - 8 * u, q->y() - 8 * u, q->x() + 8 * u, q->y() + 8 * u,
                       {palette::kBlue, 1.0});
    }
  if (content.source)
    if (auto q = at(*content.source)) {
      canvas.Disc(q->x(), q->y(), 13 * u, {palette::kBlack, 1.0});
      canvas.Disc(q->x(), q->y(), 10 * u, {palette::kOrange, 1.0});
    }
  // Legend (bottom left).
  struct Entry {
    std::string label;
    Rgb colour;
    int shape;  // 0 line, 1 disc, 2 square
  };
  std::vector<Entry> entries = {{"direct ray", RayColour(RayKind::kPrimary), 0},
                                {"reflected ray", RayColour(RayKind::kReflection), 0},
                                {"diffracted ray", RayColour(RayKind::kDiffraction), 0},
                                {"wedge (edge)", palette::kBlack, 0},
                                {"true source", palette::kOrange, 1},
                                {"array", palette::kBlue, 2},
                                {"particles", palette::kPurple, 1},
                                {"estimates (all windows)", palette::kSkyBlue, 1}};
  const int text_px = std::max(8, static_cast<int>(std::lround(22 * u)));
  const double row = 1.5 * text_px, pad = 12 * u, sample = 40 * u;
  double text_w = 0;
  for (const Entry& e : entries) text_w = std::max(text_w, font.Width(e.label, text_px));
  const double bx0 = 16 * u, by1 = camera.height - 16 * u;
  const double bx1 = bx0 + 3 * pad + sample + text_w, by0 = by1 - 2 * pad - row * entries.size();
  canvas.Rectangle(bx0, by0, bx1, by1, {palette::kGrey, 1.0});
  canvas.Rectangle(bx0 + 1.5 * u, by0 + 1.5 * u, bx1 - 1.5 * u, by1 - 1.5 * u,
                   {palette::kWhite, 0.92});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double cy = by0 + pad + row * (i + 0.5), cx = bx0 + pad + 0.5 * sample;
    const Entry& e = entries[i];
    if (e.shape == 0)
      canvas.Segments({Vec3(cx - 0.5 * sample, cy, 0), Vec3(cx + 0.5 * sample, cy, 0)},
                      {e.colour, 1.0}, 4 * u);
    else if (e.shape == 1)
      canvas.Disc(cx, cy, 7 * u, {e.colour, 1.0});
    else
      canvas.Rectangle(cx - 7 * u, cy - 7 * u, cx + 7 * u, cy + 7 * u, {e.colour, 1.0});
  }
  Image image = canvas.Read();
  for (std::size_t i = 0; i < entries.size(); ++i)
    font.Draw(&image, entries[i].label, bx0 + 2 * pad + sample, by0 + pad + row * (i + 0.5),
              text_px, palette::kBlack, HAlign::kLeft, VAlign::kMiddle);
  font.Draw(&image, content.title, 0.5 * camera.width, 24 * u,
            std::max(10, static_cast<int>(std::lround(34 * u))), palette::kBlack, HAlign::kCentre,
            VAlign::kTop);
  return image;
}

}  // namespace diffloc::render
