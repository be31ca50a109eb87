// Pixel facts of a rendered plot (issue 12): what must be where, and a comparison with a committed
// reference image. Regenerate the reference with
//   DIFFLOC_UPDATE_REFERENCE=1 build/test/tests/diffloc_tests
//   --gtest_filter=Plot.MatchesTheReference
#include "render/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image.h"
#include "render/text.h"
#include "tests/render/render_test_util.h"
#include "tests/test_util.h"

namespace diffloc::render {
namespace {

using testing::DarkestSum;
using testing::Distance;

PlotSpec LinePlot() {
  PlotSpec spec;
  spec.title = "Known line";
  spec.x_label = "x (m)";
  spec.y_label = "y (m)";
  Series s;
  s.label = "y = x";
  s.colour = palette::kVermillion;
  s.width_px = 6;
  for (int i = 0; i <= 10; ++i) {
    s.x.push_back(i);
    s.y.push_back(i);
  }
  spec.series.push_back(s);
  return spec;
}

TEST(Plot, PutsTheLineTheAxesAndTheTextWhereTheyBelong) {
  const Font font;
  PlotLayout layout;
  const Image image = RenderPlot(LinePlot(), 800, 500, font, &layout);
  ASSERT_EQ(image.width(), 800);
  ASSERT_EQ(image.height(), 500);
  EXPECT_EQ(image.At(2, 2), palette::kWhite);  // the background at a corner
  // The line's colour at a data point's pixel, and not far off it.
  const int x = static_cast<int>(std::lround(layout.PixelX(5))),
            y = static_cast<int>(std::lround(layout.PixelY(5)));
  EXPECT_LT(Distance(image.At(x, y), palette::kVermillion), 30.0);
  EXPECT_EQ(image.At(x, static_cast<int>(layout.PixelY(7))),
            palette::kWhite);  // off the line and the grid
  // The axes: black at the plot area's bottom-left corner.
  EXPECT_LT(
      DarkestSum(image, static_cast<int>(layout.left) - 1, static_cast<int>(layout.bottom) - 1,
                 static_cast<int>(layout.left) + 2, static_cast<int>(layout.bottom) + 2),
      60);
  // Text where the labels must be: the title above the plot, the x label under it, the y label
  // left of it; nothing dark in an empty stretch of the plot area.
  EXPECT_LT(DarkestSum(image, 300, 0, 500, 40), 150);
  EXPECT_LT(DarkestSum(image, 300, 470, 500, 500), 150);
  EXPECT_LT(DarkestSum(image, 0, 200, 30, 300), 150);
  EXPECT_GT(DarkestSum(image, x + 40, static_cast<int>(layout.PixelY(9)) - 5, x + 80,
                       static_cast<int>(layout.PixelY(9)) + 5),
            600);
}

TEST(Plot, MatchesTheReference) {
  const std::filesystem::path reference =
      std::filesystem::path(DIFFLOC_SOURCE_DIR) / "tests" / "data" / "render_reference_plot.png";
  PlotSpec spec = LinePlot();
  Series bars;
  bars.label = "bars";
  bars.style = SeriesStyle::kBars;
  bars.colour = palette::kBlue;
  bars.bar_width = 0.6;
  bars.x = {2, 6};
  bars.y = {3, 7};
  bars.low = {2.5, 6};
  bars.high = {3.5, 8};
  spec.series.insert(spec.series.begin(), bars);
  spec.bands.push_back({7.5, 9.5, {palette::kLightGrey, 1.0}});
  spec.band_label = "band";
  const Image image = RenderPlot(spec, 480, 300, Font());
  if (std::getenv("DIFFLOC_UPDATE_REFERENCE")) WritePng(image, reference);
  const Image ref = ReadPng(reference);
  ASSERT_EQ(ref.width(), image.width());
  ASSERT_EQ(ref.height(), image.height());
  // Within a tolerance: Mesa versions may round an edge pixel differently.
  double total = 0;
  int far = 0;
  for (std::size_t i = 0; i < ref.pixels().size(); ++i) {
    const double d = Distance(ref.pixels()[i], image.pixels()[i]);
    total += d;
    far += d > 60;
  }
  EXPECT_LT(total / ref.pixels().size(), 1.5);
  EXPECT_LT(far, static_cast<int>(0.005 * ref.pixels().size()));
}

}  // namespace
}  // namespace diffloc::render
