#include "png_writer.h"

#include <png.h>

#include <cstdio>
#include <filesystem>

namespace jcf::molrender {

std::string writePng(const std::string& path, int width, int height,
                     const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    return "writePng: " + std::to_string(rgba.size()) + " bytes is not " + std::to_string(width) +
           "x" + std::to_string(height) + " RGBA";
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGBA;
  // Written next to the destination and renamed: no half-written PNG on failure.
  std::string temporary = path + ".tmp";
  if (!png_image_write_to_file(&image, temporary.c_str(), 0, rgba.data(), 0, nullptr)) {
    std::string message = image.message;
    std::remove(temporary.c_str());
    return "cannot write " + path + ": " + message;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  return ec ? "cannot write " + path + ": " + ec.message() : "";
}

}  // namespace jcf::molrender
