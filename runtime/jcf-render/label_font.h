#pragma once
// Text for the contact sheet's labels: an 8x16 bitmap font (Terminus Bold, generated into
// label_font.inc by gen_label_font.py), printable ASCII; other bytes draw as '?'.

#include <string_view>

#include "image.h"

namespace jcf::render_cli {

constexpr int kGlyphWidth = 8, kGlyphHeight = 16;

// Width and height in pixels of `text` drawn at integer `scale`.
int textWidth(std::string_view text, int scale);
inline int textHeight(int scale) { return kGlyphHeight * scale; }
// Draws `text` with its top-left corner at (x, y); pixels outside the image are clipped.
void drawText(Image& image, int x, int y, std::string_view text, int scale, Rgba color);

}  // namespace jcf::render_cli
