// Text through FreeType (render/text.cpp): widths grow with the text and the size, drawn text
// darkens pixels where its anchor puts it and nowhere else, and a missing font is an input error.
#include "render/text.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "render/image.h"
#include "tests/render/render_test_util.h"

namespace diffloc::render {
namespace {

using testing::DarkestSum;

TEST(Text, WidthsFollowTheTextAndTheSize) {
  const Font font;
  EXPECT_EQ(font.Width("", 20), 0.0);
  const double one = font.Width("m", 20);
  EXPECT_GT(one, 5.0);
  EXPECT_LT(one, 20.0);
  EXPECT_NEAR(font.Width("mm", 20), 2 * one, 1.0);
  EXPECT_NEAR(font.Width("m", 40), 2 * one, 1.5);
  EXPECT_GT(font.Width("σ_axis", 20), font.Width("σ", 20));  // UTF-8 is one glyph per character
}

TEST(Text, DrawnWhereTheAnchorSaysAndAMissingFontIsAnInputError) {
  const Font font;
  Image image(200, 100, Rgb{255, 255, 255});
  font.Draw(&image, "Hello", 100, 50, 20, Rgb{0, 0, 0}, HAlign::kCentre, VAlign::kMiddle);
  const int half = static_cast<int>(font.Width("Hello", 20) / 2);
  EXPECT_LT(DarkestSum(image, 100 - half, 40, 100 + half, 60), 200);  // ink at the anchor
  EXPECT_EQ(DarkestSum(image, 0, 0, 200, 30), 3 * 255);               // none far above
  EXPECT_EQ(DarkestSum(image, 0, 0, 100 - half - 3, 100), 3 * 255);   // nor left of it
  EXPECT_THROW(Font("/no/such/font.ttf"), InputError);
}

}  // namespace
}  // namespace diffloc::render
