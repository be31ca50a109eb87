// Pixel facts of the offscreen figures (issue 12): what must be where on a rendered plot and
// scene, a PNG round trip, and a comparison with a committed reference image. Regenerate the
// reference with
//   DIFFLOC_UPDATE_REFERENCE=1 build/test/tests/diffloc_tests --gtest_filter=Render.PlotMatchesTheReference
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image.h"
#include "render/plot.h"
#include "render/scene.h"
#include "render/text.h"
#include "scenarios/room_builder.h"
#include "core/error.h"
#include "test_util.h"

namespace diffloc::render {
namespace {

double Distance(Rgb a, Rgb b) {
  return std::sqrt(std::pow(a.r - b.r, 2.0) + std::pow(a.g - b.g, 2.0) + std::pow(a.b - b.b, 2.0));
}

// The darkest pixel in a rectangle (text is black on white).
int DarkestSum(const Image& image, int x0, int y0, int x1, int y1) {
  int best = 3 * 255;
  for (int y = std::max(0, y0); y < std::min(image.height(), y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width(), x1); ++x) {
      const Rgb c = image.At(x, y);
      best = std::min(best, c.r + c.g + c.b);
    }
  return best;
}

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

TEST(Render, PlotPutsTheLineTheAxesAndTheTextWhereTheyBelong) {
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
  EXPECT_EQ(image.At(x, static_cast<int>(layout.PixelY(7))), palette::kWhite);  // off the line and the grid
  // The axes: black at the plot area's bottom-left corner.
  EXPECT_LT(DarkestSum(image, static_cast<int>(layout.left) - 1, static_cast<int>(layout.bottom) - 1,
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

TEST(Render, SceneMarksTheSourceWhereTheCameraProjectsIt) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());  // 7 × 7 × 3 m, the box in the middle
  SceneContent content;
  content.mesh = &mesh;
  content.source = Vec3(3.5, 5.4, 1.2);
  content.array = Vec3(3.5, 1.4, 0.6);
  content.title = "Known scene";
  const Font font;
  for (bool top : {true, false}) {
    const Camera camera = top ? Camera::TopView(mesh.Bounds(), 800, 500)
                              : Camera::Perspective(mesh.Bounds(), 800, 500);
    const Image image = RenderScene(content, camera, font);
    const auto s = camera.Project(*content.source), a = camera.Project(*content.array);
    ASSERT_TRUE(s && a);
    EXPECT_LT(Distance(image.At(static_cast<int>(s->x()), static_cast<int>(s->y())), palette::kOrange),
              30.0)
        << (top ? "top" : "perspective");
    EXPECT_LT(Distance(image.At(static_cast<int>(a->x()), static_cast<int>(a->y())), palette::kBlue),
              30.0);
    EXPECT_LT(DarkestSum(image, 300, 0, 500, 40), 150);  // the title
  }
  // Top view: outside the room's footprint the background stays white.
  const Image top = RenderScene(content, Camera::TopView(mesh.Bounds(), 800, 500), font);
  EXPECT_EQ(top.At(795, 5), palette::kWhite);
}

TEST(Render, PngRoundTripsAndBadPathsAreInputErrors) {
  const testing::TempDir dir;
  Image image(37, 23, palette::kSkyBlue);
  image.Set(3, 4, palette::kVermillion);
  WritePng(image, dir / "a.png");
  const Image back = ReadPng(dir / "a.png");
  ASSERT_EQ(back.width(), 37);
  ASSERT_EQ(back.height(), 23);
  EXPECT_EQ(back.pixels(), image.pixels());
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png.tmp"));
  EXPECT_THROW(WritePng(image, dir / "no" / "such" / "dir.png"), InputError);
  EXPECT_THROW(ReadPng(dir / "missing.png"), InputError);
  EXPECT_THROW(Font("/no/such/font.ttf"), InputError);
}

TEST(Render, PlotMatchesTheReference) {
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
