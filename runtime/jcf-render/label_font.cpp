#include "label_font.h"

#include <cstdint>

namespace jcf::render_cli {
namespace {

constexpr std::uint8_t kGlyphs[][kGlyphHeight] = {
#include "label_font.inc"
};
constexpr int kFirst = 32, kLast = 126;
static_assert(sizeof kGlyphs / sizeof kGlyphs[0] == kLast - kFirst + 1);

}  // namespace

int textWidth(std::string_view text, int scale) {
  return static_cast<int>(text.size()) * kGlyphWidth * scale;
}

void drawText(Image& image, int x, int y, std::string_view text, int scale, Rgba color) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    int code = static_cast<unsigned char>(text[i]);
    if (code < kFirst || code > kLast) code = '?';
    const std::uint8_t* glyph = kGlyphs[code - kFirst];
    const int left = x + static_cast<int>(i) * kGlyphWidth * scale;
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col)
        if (glyph[row] & (0x80 >> col))
          image.fillRect(left + col * scale, y + row * scale, scale, scale, color);
  }
}

}  // namespace jcf::render_cli
