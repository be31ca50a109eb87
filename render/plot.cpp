#include "render/plot.h"
#include "core/string_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace diffloc::render {

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

std::string TickLabel(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::string s = StringPrintf("%.*f", std::min(decimals, 6), v);
  return s;
}

namespace {

// The data range of the series on one axis (x or y), including error bars.
std::pair<double, double> Range(const PlotSpec& spec, bool x_axis, bool right) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : spec.series) {
    if (!x_axis && s.right_axis != right) continue;
    const std::vector<double>& v = x_axis ? s.x : s.y;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) continue;
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
      if (!x_axis) {
        if (i < s.low.size() && std::isfinite(s.low[i])) lo = std::min(lo, s.low[i]);
        if (i < s.high.size() && std::isfinite(s.high[i])) hi = std::max(hi, s.high[i]);
      }
    }
  }
  if (!x_axis)
    for (const Band& b : spec.bands) (void)b;
  if (x_axis)
    for (const Band& b : spec.bands) {
      lo = std::min(lo, b.x0);
      hi = std::max(hi, b.x1);
    }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-12) {
    lo -= 0.5;
    hi += 0.5;
  }
  return {lo, hi};
}

}  // namespace

Image RenderPlot(const PlotSpec& spec, int width, int height, const Font& font,
                 PlotLayout* layout_out) {
  const double u = std::min(width / 1600.0, height / 1000.0);  // sizes scale with the image
  const int title_px = std::max(10, static_cast<int>(std::lround(34 * u)));
  const int label_px = std::max(9, static_cast<int>(std::lround(26 * u)));
  const int tick_px = std::max(8, static_cast<int>(std::lround(22 * u)));
  const bool categorical = !spec.categories.empty();
  const bool has_right = std::any_of(spec.series.begin(), spec.series.end(),
                                     [](const Series& s) { return s.right_axis; });

  PlotLayout L;
  // Ranges.
  if (categorical) {
    L.x0 = -0.6;
    L.x1 = spec.categories.size() - 0.4;
  } else {
    auto [a, b] = spec.x_range ? *spec.x_range : Range(spec, true, false);
    L.x0 = a;
    L.x1 = b;
  }
  auto y_range = [&](bool right, const std::optional<std::pair<double, double>>& given) {
    if (given) return *given;
    auto [a, b] = Range(spec, false, right);
    if (spec.y_from_zero) a = std::min(a, 0.0);
    const double pad = 0.06 * (b - a);
    return std::pair{spec.y_from_zero && a >= 0 ? a : a - pad, b + pad};
  };
  std::tie(L.y0, L.y1) = y_range(false, spec.y_range);
  std::tie(L.y20, L.y21) = y_range(true, spec.y2_range);
  const std::vector<double> yt = NiceTicks(L.y0, L.y1), y2t = NiceTicks(L.y20, L.y21);
  const std::vector<double> xt = categorical ? std::vector<double>{} : NiceTicks(L.x0, L.x1, 8);
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1,
               y2step = y2t.size() > 1 ? y2t[1] - y2t[0] : 1;
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;

  // Margins from the text they hold.
  double ytick_w = 0, y2tick_w = 0;
  for (double t : yt) ytick_w = std::max(ytick_w, font.Width(TickLabel(t, ystep), tick_px));
  for (double t : y2t) y2tick_w = std::max(y2tick_w, font.Width(TickLabel(t, y2step), tick_px));
  double cat_w = 0;
  for (const std::string& c : spec.categories) cat_w = std::max(cat_w, font.Width(c, tick_px));
  L.left = 30 * u + label_px * 1.4 + ytick_w + 16 * u;
  L.right = width - (has_right ? 30 * u + label_px * 1.4 + y2tick_w + 16 * u : 40 * u);
  L.top = 30 * u + title_px * 1.6;
  const double slot = categorical ? (L.right - L.left) / (L.x1 - L.x0) : 0;
  const bool turn = categorical && cat_w > 0.95 * slot;
  L.bottom = height - (20 * u + label_px * 1.6 + (turn ? cat_w + 14 * u : tick_px * 1.6 + 10 * u));

  // Legend entries, laid out in rows between the title and the plot area.
  struct Entry {
    std::string label;
    Rgb colour;
    SeriesStyle style;
    bool hollow;
    double width;
  };
  std::vector<Entry> entries;
  for (const Series& s : spec.series)
    if (!s.label.empty()) entries.push_back({s.label, s.colour, s.style, s.hollow, s.width_px});
  if (!spec.band_label.empty() && !spec.bands.empty())
    entries.push_back(
        {spec.band_label, spec.bands.front().colour.rgb, SeriesStyle::kBars, false, 0});
  const double row = tick_px * 1.5, sample_w = 44 * u, gap = 30 * u;
  std::vector<double> legend_x(entries.size()), legend_y(entries.size());
  {
    double x = L.left, y = L.top + 0.5 * row;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double w = sample_w + 10 * u + font.Width(entries[i].label, tick_px);
      if (x > L.left && x + w > L.right) {
        x = L.left;
        y += row;
      }
      legend_x[i] = x;
      legend_y[i] = y;
      x += w + gap;
    }
    if (!entries.empty()) L.top = y + 0.5 * row + 14 * u;
  }

  Canvas canvas(width, height);
  canvas.Begin2D();
  // Bands, then the grid.
  for (const Band& b : spec.bands)
    canvas.Rectangle(std::max(L.left, L.PixelX(b.x0)), L.top, std::min(L.right, L.PixelX(b.x1)),
                     L.bottom, b.colour);
  std::vector<Vec3> grid;
  for (double t : yt) {
    grid.push_back(Vec3(L.left, L.PixelY(t), 0));
    grid.push_back(Vec3(L.right, L.PixelY(t), 0));
  }
  canvas.Segments(grid, {palette::kLightGrey, 1.0}, std::max(1.0, 1.2 * u));
  // Series: bars first, then lines, then markers.
  auto px = [&](double x) { return L.PixelX(x); };
  for (int pass = 0; pass < 3; ++pass)
    for (const Series& s : spec.series) {
      const bool bars = s.style == SeriesStyle::kBars;
      const bool line = s.style == SeriesStyle::kLine || s.style == SeriesStyle::kLineAndMarkers;
      const bool markers =
          s.style == SeriesStyle::kMarkers || s.style == SeriesStyle::kLineAndMarkers;
      const double base = L.PixelY(std::max(s.right_axis ? L.y20 : L.y0, 0.0), s.right_axis);
      if (pass == 0 && bars)
        for (std::size_t i = 0; i < s.y.size(); ++i) {
          if (!std::isfinite(s.y[i])) continue;
          const double x = s.x[i] + s.x_offset;
          canvas.Rectangle(px(x - 0.5 * s.bar_width), L.PixelY(s.y[i], s.right_axis),
                           px(x + 0.5 * s.bar_width), base, {s.colour, 1.0});
        }
      if (pass == 1 && line) {
        std::vector<Vec3> run;
        for (std::size_t i = 0; i <= s.y.size(); ++i) {
          if (i < s.y.size() && std::isfinite(s.y[i])) {
            run.push_back(Vec3(px(s.x[i] + s.x_offset), L.PixelY(s.y[i], s.right_axis), 0));
            continue;
          }
          if (i < s.y.size() && s.connect_gaps) continue;
          if (run.size() > 1) canvas.Polyline(run, {s.colour, 1.0}, s.width_px * u);
          run.clear();
        }
      }
      if (pass == 2) {
        // Error bars (with caps), then markers.
        std::vector<Vec3> bars_px;
        for (std::size_t i = 0; i < s.y.size(); ++i) {
          if (i >= s.low.size() || i >= s.high.size()) break;
          if (!std::isfinite(s.low[i]) || !std::isfinite(s.high[i])) continue;
          const double x = px(s.x[i] + s.x_offset), cap = 8 * u;
          const double a = L.PixelY(s.low[i], s.right_axis), b = L.PixelY(s.high[i], s.right_axis);
          for (const auto& [p, q] : {std::pair{Vec3(x, a, 0), Vec3(x, b, 0)},
                                     {Vec3(x - cap, a, 0), Vec3(x + cap, a, 0)},
                                     {Vec3(x - cap, b, 0), Vec3(x + cap, b, 0)}}) {
            bars_px.push_back(p);
            bars_px.push_back(q);
          }
        }
        canvas.Segments(bars_px, {bars ? palette::kBlack : s.colour, 1.0}, 2.0 * u);
        if (markers)
          for (std::size_t i = 0; i < s.y.size(); ++i) {
            if (!std::isfinite(s.y[i])) continue;
            const double x = px(s.x[i] + s.x_offset), y = L.PixelY(s.y[i], s.right_axis);
            canvas.Disc(x, y, s.marker_px * u, {s.hollow ? palette::kBlack : s.colour, 1.0});
            if (s.hollow) canvas.Disc(x, y, (s.marker_px - 2.5) * u, {palette::kWhite, 1.0});
          }
      }
    }
  // Axes and ticks.
  const double axis_w = std::max(1.0, 2.0 * u), tick_len = 8 * u;
  std::vector<Vec3> axes = {Vec3(L.left, L.top, 0), Vec3(L.left, L.bottom, 0),
                            Vec3(L.left, L.bottom, 0), Vec3(L.right, L.bottom, 0)};
  if (has_right) {
    axes.push_back(Vec3(L.right, L.top, 0));
    axes.push_back(Vec3(L.right, L.bottom, 0));
  }
  for (double t : yt) {
    axes.push_back(Vec3(L.left - tick_len, L.PixelY(t), 0));
    axes.push_back(Vec3(L.left, L.PixelY(t), 0));
  }
  if (has_right)
    for (double t : y2t) {
      axes.push_back(Vec3(L.right, L.PixelY(t, true), 0));
      axes.push_back(Vec3(L.right + tick_len, L.PixelY(t, true), 0));
    }
  for (double t : xt) {
    axes.push_back(Vec3(px(t), L.bottom, 0));
    axes.push_back(Vec3(px(t), L.bottom + tick_len, 0));
  }
  for (std::size_t i = 0; i < spec.categories.size(); ++i) {
    axes.push_back(Vec3(px(i), L.bottom, 0));
    axes.push_back(Vec3(px(i), L.bottom + tick_len, 0));
  }
  canvas.Segments(axes, {palette::kBlack, 1.0}, axis_w);

  // Legend: rows above the plot area, under the title; samples now, text after the read.
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    const double cy = legend_y[i], sx0 = legend_x[i], sx1 = sx0 + sample_w;
    if (e.style == SeriesStyle::kBars) {
      canvas.Rectangle(sx0, cy - 0.3 * row, sx1, cy + 0.3 * row, {e.colour, 1.0});
    } else {
      if (e.style != SeriesStyle::kMarkers)
        canvas.Segments({Vec3(sx0, cy, 0), Vec3(sx1, cy, 0)}, {e.colour, 1.0}, e.width * u);
      if (e.style != SeriesStyle::kLine) {
        canvas.Disc(0.5 * (sx0 + sx1), cy, 6 * u, {e.hollow ? palette::kBlack : e.colour, 1.0});
        if (e.hollow) canvas.Disc(0.5 * (sx0 + sx1), cy, 3.5 * u, {palette::kWhite, 1.0});
      }
    }
  }

  Image image = canvas.Read();
  // Text.
  const Rgb ink = palette::kBlack;
  font.Draw(&image, spec.title, 0.5 * (L.left + L.right), 30 * u, title_px, ink, HAlign::kCentre,
            VAlign::kTop);
  for (double t : yt)
    font.Draw(&image, TickLabel(t, ystep), L.left - tick_len - 6 * u, L.PixelY(t), tick_px, ink,
              HAlign::kRight, VAlign::kMiddle);
  for (double t : y2t)
    if (has_right)
      font.Draw(&image, TickLabel(t, y2step), L.right + tick_len + 6 * u, L.PixelY(t, true),
                tick_px, ink, HAlign::kLeft, VAlign::kMiddle);
  for (double t : xt)
    font.Draw(&image, TickLabel(t, xstep), px(t), L.bottom + tick_len + 4 * u, tick_px, ink,
              HAlign::kCentre, VAlign::kTop);
  for (std::size_t i = 0; i < spec.categories.size(); ++i) {
    if (turn)
      font.Draw(&image, spec.categories[i], px(i), L.bottom + tick_len + 6 * u, tick_px, ink,
                HAlign::kRight, VAlign::kMiddle, true);
    else
      font.Draw(&image, spec.categories[i], px(i), L.bottom + tick_len + 4 * u, tick_px, ink,
                HAlign::kCentre, VAlign::kTop);
  }
  font.Draw(&image, spec.x_label, 0.5 * (L.left + L.right), height - 20 * u, label_px, ink,
            HAlign::kCentre, VAlign::kBottom);
  font.Draw(&image, spec.y_label, 24 * u, 0.5 * (L.top + L.bottom), label_px, ink, HAlign::kCentre,
            VAlign::kTop, true);
  if (has_right)
    font.Draw(&image, spec.y2_label, width - 24 * u - label_px, 0.5 * (L.top + L.bottom), label_px,
              ink, HAlign::kCentre, VAlign::kTop, true);
  for (std::size_t i = 0; i < entries.size(); ++i)
    font.Draw(&image, entries[i].label, legend_x[i] + sample_w + 10 * u, legend_y[i], tick_px, ink,
              HAlign::kLeft, VAlign::kMiddle);
  if (layout_out) *layout_out = L;
  return image;
}

}  // namespace diffloc::render
