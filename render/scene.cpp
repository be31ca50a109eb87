#include "render/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "render/canvas.h"
#include "render/plot.h"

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

// Track k's colour: the series colours without orange (the true sources') and blue (the
// array's), cycling.
Rgb TrackColour(int k) {
  static const Rgb kColours[] = {palette::kSkyBlue, palette::kVermillion, palette::kGreen,
                                 palette::kPurple, palette::kYellow};
  const int n = static_cast<int>(sizeof(kColours) / sizeof(kColours[0]));
  return kColours[((k % n) + n) % n];
}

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

// The layout both cameras share, in pixels of a width × height image: the title strip on top and
// the legend's column on the right. `u` scales sizes drawn for 1600 × 1000.
double LayoutUnit(int width, int height) { return std::min(width / 1600.0, height / 1000.0); }
double TitleStripPx(int height) { return 0.09 * height; }
double LegendLeftPx(int width) { return 0.76 * width; }

}  // namespace

Camera Camera::TopView(const Box3& bounds, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.orthographic = true;
  c.forward = -Vec3::UnitZ();
  c.legend_left_px = LegendLeftPx(width);
  c.metre_axes = bounds;
  // The box's x-y extent at one scale into the area the title, the axes' labels (left, below)
  // and the legend leave.
  const double u = LayoutUnit(width, height);
  const double x0 = 130 * u, x1 = c.legend_left_px - 30 * u;
  const double y0 = TitleStripPx(height) + 10 * u, y1 = height - 100 * u;
  const Vec3 size = bounds.sizes().cwiseMax(1e-3), centre = bounds.center();
  const double scale = std::min((x1 - x0) / size.x(), (y1 - y0) / size.y());  // pixels per metre
  // A room narrower than the area: the room and the legend move together to the image's centre.
  const double spare = (x1 - x0) - scale * size.x();
  const double shift = 0.5 * spare;
  c.legend_left_px -= shift;
  const double l = centre.x() - (x0 + 0.5 * scale * size.x() + shift) / scale;
  const double t = centre.y() + 0.5 * (y0 + y1) / scale;
  c.clip_from_world = Ortho(l, l + width / scale, t - height / scale, t, -bounds.max().z() - 1,
                            -bounds.min().z() + 1);
  return c;
}

Camera Camera::Perspective(const Box3& bounds, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.orthographic = false;
  c.legend_left_px = LegendLeftPx(width);
  const Vec3 size = bounds.sizes(), centre = bounds.center();
  const double radius = 0.5 * size.norm();
  c.eye = centre + Vec3(-0.9, -1.3, 1.1).normalized() * radius * 2.4;
  c.forward = (centre - c.eye).normalized();
  const double fovy = 42.0 * std::numbers::pi / 180.0, aspect = c.legend_left_px / height;
  const double n = 0.1, f = 10 * radius + 10, t = n * std::tan(fovy / 2), r = t * aspect;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = n / r;
  P(1, 1) = n / t;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = -1;
  // Clip x from [-1, 1] to the part of the image left of the legend's column.
  const double squeeze = c.legend_left_px / width;
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  S(0, 0) = squeeze;
  S(0, 3) = squeeze - 1;
  c.clip_from_world = S * P * LookAt(c.eye, centre - Vec3(0, 0, 0.1 * size.z()), Vec3::UnitZ());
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
  const double u = LayoutUnit(camera.width, camera.height);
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
  auto polyline = [&](const std::vector<Vec3>& points, Rgb colour) {
    std::vector<Vec3> pixels;
    for (const Vec3& p : points)
      if (auto q = at(p)) pixels.push_back(Vec3(q->x(), q->y(), 0));
    if (pixels.size() > 1) canvas.Polyline(pixels, {colour, 1.0}, 3.0 * u);
  };
  for (const std::vector<Vec3>& track : content.source_tracks) polyline(track, palette::kOrange);
  polyline(content.array_track, palette::kBlue);
  for (const Vec3& p : content.particles)
    if (auto q = at(p)) canvas.Disc(q->x(), q->y(), 3.5 * u, {palette::kPurple, 0.8});
  const bool per_track = !content.estimate_tracks.empty();
  if (per_track && content.estimate_tracks.size() != content.estimates.size())
    throw std::invalid_argument("RenderScene: estimate_tracks must be parallel to estimates");
  for (std::size_t i = 0; i < content.estimates.size(); ++i)
    if (auto q = at(content.estimates[i])) {
      canvas.Disc(q->x(), q->y(), 7 * u, {palette::kBlack, 1.0});
      canvas.Disc(q->x(), q->y(), 4.5 * u,
                  {per_track ? TrackColour(content.estimate_tracks[i]) : palette::kSkyBlue, 1.0});
    }
  if (content.array)
    if (auto q = at(*content.array)) {
      canvas.Rectangle(q->x() - 11 * u, q->y() - 11 * u, q->x() + 11 * u, q->y() + 11 * u,
                       {palette::kBlack, 1.0});
      canvas.Rectangle(q->x() - 8 * u, q->y() - 8 * u, q->x() + 8 * u, q->y() + 8 * u,
                       {palette::kBlue, 1.0});
    }
  std::vector<Vec3> sources = content.other_sources;
  if (content.source) sources.insert(sources.begin(), *content.source);
  for (const Vec3& source : sources)
    if (auto q = at(source)) {
      canvas.Disc(q->x(), q->y(), 13 * u, {palette::kBlack, 1.0});
      canvas.Disc(q->x(), q->y(), 10 * u, {palette::kOrange, 1.0});
    }
  const int text_px = std::max(8, static_cast<int>(std::lround(22 * u)));
  // A top view's metre axes: ticks below the box's lower side and left of its left side.
  struct Label {
    std::string text;
    double x, y;
    HAlign h;
    VAlign v;
  };
  std::vector<Label> labels;
  if (camera.metre_axes) {
    const Box3& box = *camera.metre_axes;
    const double z = box.max().z(), gap = 6 * u, tick = 8 * u;
    const auto corner = at(Vec3(box.min().x(), box.min().y(), z));
    const auto far = at(Vec3(box.max().x(), box.max().y(), z));
    if (corner && far) {
      const double ax = corner->x() - gap, ay = corner->y() + gap;  // the axes' pixel lines
      std::vector<Vec3> lines = {Vec3(ax, ay, 0), Vec3(far->x(), ay, 0), Vec3(ax, ay, 0),
                                 Vec3(ax, far->y(), 0)};
      const std::vector<double> xt = NiceTicks(box.min().x(), box.max().x(), 8),
                                yt = NiceTicks(box.min().y(), box.max().y(), 6);
      const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1,
                   ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
      for (double t : xt)
        if (auto q = at(Vec3(t, box.min().y(), z))) {
          lines.insert(lines.end(), {Vec3(q->x(), ay, 0), Vec3(q->x(), ay + tick, 0)});
          labels.push_back(
              {TickLabel(t, xstep), q->x(), ay + tick + 4 * u, HAlign::kCentre, VAlign::kTop});
        }
      for (double t : yt)
        if (auto q = at(Vec3(box.min().x(), t, z))) {
          lines.insert(lines.end(), {Vec3(ax, q->y(), 0), Vec3(ax - tick, q->y(), 0)});
          labels.push_back(
              {TickLabel(t, ystep), ax - tick - 6 * u, q->y(), HAlign::kRight, VAlign::kMiddle});
        }
      canvas.Segments(lines, {palette::kBlack, 1.0}, std::max(1.0, 2.0 * u));
      labels.push_back({"x (m)", 0.5 * (ax + far->x()), ay + tick + 4 * u + 1.5 * text_px,
                        HAlign::kCentre, VAlign::kTop});
      labels.push_back(
          {"y (m)", ax - tick - 6 * u, far->y() - 1.2 * text_px, HAlign::kRight, VAlign::kBottom});
    }
  }
  // The legend, in the camera's column on the right: only what the scene shows.
  struct Entry {
    std::string label;
    Rgb colour;
    int shape;  // 0 line, 1 disc, 2 square
  };
  std::vector<Entry> entries;
  if (!content.trees.empty())
    entries.insert(entries.end(), {{"direct ray", RayColour(RayKind::kPrimary), 0},
                                   {"reflected ray", RayColour(RayKind::kReflection), 0},
                                   {"diffracted ray", RayColour(RayKind::kDiffraction), 0}});
  if (!content.wedges.empty()) entries.push_back({"wedge (edge)", palette::kBlack, 0});
  if (sources.size() == 1) entries.push_back({"true source", palette::kOrange, 1});
  if (sources.size() > 1) entries.push_back({"true sources", palette::kOrange, 1});
  if (std::any_of(content.source_tracks.begin(), content.source_tracks.end(),
                  [](const std::vector<Vec3>& t) { return t.size() > 1; }))
    entries.push_back({content.source_tracks.size() > 1 ? "sources' tracks" : "source's track",
                       palette::kOrange, 0});
  if (content.array) entries.push_back({"array", palette::kBlue, 2});
  if (content.array_track.size() > 1) entries.push_back({"array's track", palette::kBlue, 0});
  if (!content.particles.empty()) entries.push_back({"particles", palette::kPurple, 1});
  if (!content.estimates.empty() && !per_track)
    entries.push_back({"estimates (all windows)", palette::kSkyBlue, 1});
  if (per_track) {
    std::vector<int> ids = content.estimate_tracks;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (int id : ids)
      entries.push_back({"estimates, track " + std::to_string(id), TrackColour(id), 1});
  }
  const double pad = 12 * u, sample = 40 * u;
  const double bx0 = camera.legend_left_px + 10 * u, bx1 = camera.width - 10 * u;
  double text_w = 0;
  for (const Entry& e : entries) text_w = std::max(text_w, font.Width(e.label, text_px));
  // Text that would overflow the column is set smaller.
  const double room = bx1 - bx0 - 3 * pad - sample;
  const int legend_px =
      text_w > room ? std::max(6, static_cast<int>(text_px * room / text_w)) : text_px;
  const double row = 1.5 * legend_px;
  const double by0 = TitleStripPx(camera.height) + 10 * u,
               by1 = by0 + 2 * pad + row * entries.size();
  if (!entries.empty()) {
    canvas.Rectangle(bx0, by0, bx1, by1, {palette::kGrey, 1.0});
    canvas.Rectangle(bx0 + 1.5 * u, by0 + 1.5 * u, bx1 - 1.5 * u, by1 - 1.5 * u,
                     {palette::kWhite, 1.0});
  }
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
              legend_px, palette::kBlack, HAlign::kLeft, VAlign::kMiddle);
  for (const Label& l : labels)
    font.Draw(&image, l.text, l.x, l.y, text_px, palette::kBlack, l.h, l.v);
  font.Draw(&image, content.title, 0.5 * camera.width, 24 * u,
            std::max(10, static_cast<int>(std::lround(34 * u))), palette::kBlack, HAlign::kCentre,
            VAlign::kTop);
  return image;
}

}  // namespace diffloc::render
