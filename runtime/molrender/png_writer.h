#pragma once
// Writes RGBA8 pixels (top row first) as a PNG with libpng; returns "" or an error.

#include <cstdint>
#include <string>
#include <vector>

namespace jcf::molrender {

std::string writePng(const std::string& path, int width, int height,
                     const std::vector<std::uint8_t>& rgba);

}  // namespace jcf::molrender
