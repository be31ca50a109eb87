// The offscreen canvas (render/canvas.cpp, OSMesa): rectangles and discs land on the pixels
// they cover in plot mode, and a triangle in scene mode fills its projection.
#include "render/canvas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/render_test_util.h"

namespace diffloc::render {
namespace {

using testing::Distance;

TEST(Canvas, PlotModeRectangleAndDiscCoverTheirPixels) {
  Canvas canvas(100, 80, palette::kWhite, 3);
  canvas.Begin2D();
  canvas.Rectangle(10, 10, 40.5, 30, {palette::kVermillion});  // pixel 40 half covered
  canvas.Disc(70, 50, 8, {Rgb{0, 0, 255}});
  const Image image = canvas.Read();
  ASSERT_EQ(image.width(), 100);
  ASSERT_EQ(image.height(), 80);
  EXPECT_LT(Distance(image.At(25, 20), palette::kVermillion), 3);  // inside the rectangle
  EXPECT_LT(Distance(image.At(5, 5), palette::kWhite), 1);         // outside everything
  EXPECT_LT(Distance(image.At(70, 50), Rgb{0, 0, 255}), 3);        // the disc's centre
  EXPECT_LT(Distance(image.At(70, 60), palette::kWhite), 1);       // 10 px from it: outside
  // The rectangle's edge is antialiased: a pixel half covered is between the two colours.
  const Rgb edge = image.At(40, 20);
  EXPECT_GT(Distance(edge, palette::kWhite), 20);
  EXPECT_GT(Distance(edge, palette::kVermillion), 20);
}

TEST(Canvas, SceneModeTriangleFillsItsProjection) {
  Canvas canvas(64, 64, palette::kWhite, 2);
  canvas.Begin3D(Eigen::Matrix4d::Identity());  // clip space = world: x, y in [−1, 1]
  canvas.Triangles({Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(-1, 1, 0)}, {{Rgb{0, 128, 0}}});
  const Image image = canvas.Read();
  EXPECT_LT(Distance(image.At(10, 54), Rgb{0, 128, 0}), 3);   // lower left half (y down)
  EXPECT_LT(Distance(image.At(54, 10), palette::kWhite), 1);  // the upper right half is empty
}

}  // namespace
}  // namespace diffloc::render
