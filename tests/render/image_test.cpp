// Images: a PNG round trip, and bad paths are input errors.
#include "render/image.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/text.h"
#include "tests/test_util.h"

namespace diffloc::render {
namespace {

TEST(Image, PngRoundTripsAndBadPathsAreInputErrors) {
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

}  // namespace
}  // namespace diffloc::render
