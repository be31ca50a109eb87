// diffloc::render — text through FreeType with a Debian font (DejaVu Sans), antialiased,
// composited onto an Image after the geometry (DESIGN §13).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"

namespace diffloc::render {

enum class HAlign { kLeft, kCentre, kRight };
enum class VAlign { kBaseline, kMiddle, kTop, kBottom };

// Where Debian's fonts-dejavu-core puts DejaVu Sans.
inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class Font {
 public:
  // Throws InputError naming the file when FreeType cannot open it.
  explicit Font(const std::filesystem::path& ttf = kDefaultFont);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Width in pixels of UTF-8 `text` at `pixel_size` (the em height).
  double Width(const std::string& text, int pixel_size) const;
  // Draws `text` anchored at (x, y); `vertical` turns it 90° counter-clockwise (reading upwards,
  // for a y axis label), the anchor then applying to the turned text.
  void Draw(Image* image, const std::string& text, double x, double y, int pixel_size, Rgb colour,
            HAlign h = HAlign::kLeft, VAlign v = VAlign::kBaseline, bool vertical = false) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace diffloc::render
