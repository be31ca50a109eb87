// diffloc::render — an 8-bit RGB image and the colours the figures use (DESIGN §13).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace diffloc::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// The Okabe–Ito palette (colour-blind safe), in the order the figures use it.
namespace palette {
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kOrange{230, 159, 0};
inline constexpr Rgb kSkyBlue{86, 180, 233};
inline constexpr Rgb kGreen{0, 158, 115};
inline constexpr Rgb kYellow{240, 228, 66};
inline constexpr Rgb kBlue{0, 114, 178};
inline constexpr Rgb kVermillion{213, 94, 0};
inline constexpr Rgb kPurple{204, 121, 167};
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kGrey{120, 120, 120};
inline constexpr Rgb kLightGrey{225, 225, 225};
// Series colours in order: blue, vermillion, green, purple, orange, sky blue.
Rgb Series(int i);
}  // namespace palette

// Row-major, top row first.
class Image {
 public:
  Image() = default;
  Image(int width, int height, Rgb fill = palette::kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb At(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  void Set(int x, int y, Rgb c) { pixels_[static_cast<std::size_t>(y) * width_ + x] = c; }
  // c blended over the pixel with coverage a ∈ [0, 1]; ignored outside the image.
  void Blend(int x, int y, Rgb c, double a);
  const std::vector<Rgb>& pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgb> pixels_;
};

// Writes an 8-bit RGB PNG through libpng, atomically (a temporary file renamed into place).
// Throws InputError naming the file when it cannot be written.
void WritePng(const Image& image, const std::filesystem::path& path);
// Reads an 8-bit RGB or RGBA PNG (for the tests' reference comparison). Throws InputError.
Image ReadPng(const std::filesystem::path& path);

}  // namespace diffloc::render
