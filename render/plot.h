// diffloc::render — 2D plots that read like a good matplotlib figure: axes with ticks and units,
// a title, a legend, an optional second y axis, shaded x intervals, lines, markers with error
// bars, grouped bars on categories (DESIGN §13).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/image.h"
#include "render/text.h"

namespace diffloc::render {

enum class SeriesStyle { kLine, kMarkers, kLineAndMarkers, kBars };

struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  // Error bars (absolute values, same length as y) or empty; NaN entries are skipped (as are NaN
  // y).
  std::vector<double> low, high;
  Rgb colour = palette::kBlue;
  SeriesStyle style = SeriesStyle::kLine;
  double width_px = 3.0;    // line width
  double marker_px = 6.0;   // marker radius
  bool right_axis = false;  // against the second y axis
  // Bars and markers on categories: the offset from the category's centre, in categories, and
  // the bar's width in categories.
  double x_offset = 0.0, bar_width = 0.8;
  bool hollow = false;        // markers drawn as rings (e.g. reference values)
  bool connect_gaps = false;  // lines run across NaN points instead of breaking there
};

// Shaded interval [x0, x1] across the whole plot height, behind the series.
struct Band {
  double x0 = 0, x1 = 0;
  Rgba colour{palette::kLightGrey, 1.0};
};

struct PlotSpec {
  std::string title;
  std::string x_label, y_label, y2_label;  // with units, e.g. "time (s)"
  std::vector<Series> series;
  std::vector<Band> bands;
  std::string band_label;  // legend entry for the bands (empty: none)
  // Categorical x: tick i at x = i labelled categories[i] (turned 90° when they do not fit).
  std::vector<std::string> categories;
  std::optional<std::pair<double, double>> x_range, y_range, y2_range;  // else from the data
  bool y_from_zero = true;  // the automatic y ranges include 0
};

// Where data lands on the image: the plot area and its axes' mappings (for the tests).
struct PlotLayout {
  double left = 0, right = 0, top = 0, bottom = 0;  // the plot area, pixels
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1, y20 = 0, y21 = 1;
  double PixelX(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double PixelY(double y, bool right_axis = false) const {
    const double a = right_axis ? y20 : y0, b = right_axis ? y21 : y1;
    return bottom - (y - a) / (b - a) * (bottom - top);
  }
};

// Draws `spec` on a width × height image; `layout` (optional) receives the mapping used.
Image RenderPlot(const PlotSpec& spec, int width, int height, const Font& font,
                 PlotLayout* layout = nullptr);

// Round tick values covering [lo, hi], about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target = 6);

// A tick's label with as many decimals as the ticks' `step` needs (0.5 → "2.5", 2 → "4").
std::string TickLabel(double value, double step);

}  // namespace diffloc::render
