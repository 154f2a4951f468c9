#pragma once
// An RGBA8 image, top row first: what the renderer reads back and the contact sheet composes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace jcf::render_cli {

using Rgba = std::array<std::uint8_t, 4>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  Image() = default;
  Image(int w, int h, Rgba fill);
  // Copies `source` with its top-left corner at (x, y); what falls outside is clipped.
  void paste(const Image& source, int x, int y);
  void fillRect(int x, int y, int w, int h, Rgba color);
  void set(int x, int y, Rgba color);
};

}  // namespace jcf::render_cli
