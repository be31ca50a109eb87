// Helpers shared by the rendering tests (tests/render): colour distance and the darkest pixel
// of a rectangle.
#pragma once

#include <algorithm>
#include <cmath>

#include "render/image.h"

namespace diffloc::render::testing {

// Euclidean distance between two colours in RGB.
inline double Distance(Rgb a, Rgb b) {
  return std::sqrt(std::pow(a.r - b.r, 2.0) + std::pow(a.g - b.g, 2.0) + std::pow(a.b - b.b, 2.0));
}

// The darkest pixel's r + g + b in [x0, x1) × [y0, y1), clipped to the image (text is black on
// white).
inline int DarkestSum(const Image& image, int x0, int y0, int x1, int y1) {
  int best = 3 * 255;
  for (int y = std::max(0, y0); y < std::min(image.height(), y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width(), x1); ++x) {
      const Rgb c = image.At(x, y);
      best = std::min(best, c.r + c.g + c.b);
    }
  return best;
}

}  // namespace diffloc::render::testing
