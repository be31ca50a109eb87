#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <vector>

#include "core/error.h"

namespace diffloc::render {

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
};

namespace {

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> Decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = s[i];
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + extra >= s.size() + (extra == 0 ? 1 : 0)) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

// The text as a coverage bitmap: width × height, baseline at row `ascent`.
struct Coverage {
  int width = 0, height = 0, ascent = 0;
  std::vector<float> a;
};

Coverage Rasterize(FT_Face face, const std::string& text, int size) {
  FT_Set_Pixel_Sizes(face, 0, size);
  const int ascent = static_cast<int>(std::ceil(face->size->metrics.ascender / 64.0));
  const int descent = static_cast<int>(std::ceil(-face->size->metrics.descender / 64.0));
  double width = 0;
  const std::vector<char32_t> cps = Decode(text);
  for (char32_t cp : cps)
    if (FT_Load_Char(face, cp, FT_LOAD_DEFAULT) == 0) width += face->glyph->advance.x / 64.0;
  Coverage c;
  c.width = static_cast<int>(std::ceil(width)) + 2;
  c.height = ascent + descent;
  c.ascent = ascent;
  c.a.assign(static_cast<std::size_t>(c.width) * c.height, 0.0f);
  double pen = 0;
  for (char32_t cp : cps) {
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    const int x0 = static_cast<int>(std::lround(pen)) + g->bitmap_left;
    const int y0 = ascent - g->bitmap_top;
    for (unsigned r = 0; r < bm.rows; ++r)
      for (unsigned col = 0; col < bm.width; ++col) {
        const int x = x0 + static_cast<int>(col), y = y0 + static_cast<int>(r);
        if (x < 0 || y < 0 || x >= c.width || y >= c.height) continue;
        float& v = c.a[static_cast<std::size_t>(y) * c.width + x];
        v = std::min(1.0f, v + bm.buffer[r * bm.pitch + col] / 255.0f);
      }
    pen += g->advance.x / 64.0;
  }
  return c;
}

}  // namespace

Font::Font(const std::filesystem::path& ttf) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw InputError("FreeType could not start");
  if (FT_New_Face(impl_->library, ttf.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw InputError(ttf.string() + ": FreeType cannot open the font (install fonts-dejavu-core)");
  }
}

Font::~Font() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

double Font::Width(const std::string& text, int pixel_size) const {
  FT_Set_Pixel_Sizes(impl_->face, 0, pixel_size);
  double width = 0;
  for (char32_t cp : Decode(text))
    if (FT_Load_Char(impl_->face, cp, FT_LOAD_DEFAULT) == 0)
      width += impl_->face->glyph->advance.x / 64.0;
  return width;
}

void Font::Draw(Image* image, const std::string& text, double x, double y, int pixel_size,
                Rgb colour, HAlign h, VAlign v, bool vertical) const {
  const Coverage c = Rasterize(impl_->face, text, pixel_size);
  // Offsets of the bitmap's top-left from the anchor, in the text's own (unturned) frame.
  const double along = h == HAlign::kLeft ? 0 : h == HAlign::kCentre ? -0.5 * c.width : -c.width;
  const double cap = 0.72 * pixel_size;  // about the height of a capital above the baseline
  const double across = v == VAlign::kBaseline ? -c.ascent
                        : v == VAlign::kMiddle ? -c.ascent + 0.5 * cap
                        : v == VAlign::kTop    ? -c.ascent + cap
                                               : -c.height;
  const int ox = static_cast<int>(std::lround(x)), oy = static_cast<int>(std::lround(y));
  for (int r = 0; r < c.height; ++r)
    for (int col = 0; col < c.width; ++col) {
      const float a = c.a[static_cast<std::size_t>(r) * c.width + col];
      if (a <= 0) continue;
      const int u = static_cast<int>(std::lround(along)) + col;  // along the text
      const int w = static_cast<int>(std::lround(across)) + r;   // down the text
      if (vertical)
        image->Blend(ox + w, oy - u, colour, a);  // turned: along goes up, down goes right
      else
        image->Blend(ox + u, oy + w, colour, a);
    }
}

}  // namespace diffloc::render
