#include "image.h"

#include <algorithm>
#include <cstring>

namespace jcf::render_cli {

Image::Image(int w, int h, Rgba fill) : width(w), height(h) {
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], fill.data(), 4);
}

void Image::set(int x, int y, Rgba color) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::memcpy(&rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x)) *
                    4],
              color.data(), 4);
}

void Image::fillRect(int x, int y, int w, int h, Rgba color) {
  for (int row = std::max(0, y); row < std::min(height, y + h); ++row)
    for (int col = std::max(0, x); col < std::min(width, x + w); ++col) set(col, row, color);
}

void Image::paste(const Image& source, int x, int y) {
  const int left = std::max(0, x), right = std::min(width, x + source.width);
  if (left >= right) return;
  for (int row = std::max(0, y); row < std::min(height, y + source.height); ++row) {
    const std::size_t from =
        (static_cast<std::size_t>(row - y) * static_cast<std::size_t>(source.width) +
         static_cast<std::size_t>(left - x)) *
        4;
    const std::size_t to = (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(left)) *
                           4;
    std::memcpy(&rgba[to], &source.rgba[from], static_cast<std::size_t>(right - left) * 4);
  }
}

}  // namespace jcf::render_cli
