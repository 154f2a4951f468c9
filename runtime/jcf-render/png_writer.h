#pragma once
// Writes RGBA8 pixels (top row first) as a PNG with libpng, atomically (jcf/fileio), never over
// one of `inputs`; returns "" or an error.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace jcf::render_cli {

std::string writePng(const std::string& path, int width, int height,
                     const std::vector<std::uint8_t>& rgba,
                     std::span<const std::string> inputs = {});

}  // namespace jcf::render_cli
