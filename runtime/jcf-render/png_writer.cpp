#include "png_writer.h"

#include <png.h>

#include "jcf/fileio/atomic_write.h"

namespace jcf::render_cli {

std::string writePng(const std::string& path, int width, int height,
                     const std::vector<std::uint8_t>& rgba, std::span<const std::string> inputs) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    return "writePng: " + std::to_string(rgba.size()) + " bytes is not " + std::to_string(width) +
           "x" + std::to_string(height) + " RGBA";
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGBA;
  // Encoded in memory (first asking for the size), then written atomically.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, rgba.data(), 0, nullptr))
    return "cannot encode " + path + ": " + image.message;
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, rgba.data(), 0, nullptr))
    return "cannot encode " + path + ": " + image.message;
  bytes.resize(size);
  return fileio::writeFileAtomically(path, bytes, inputs);
}

}  // namespace jcf::render_cli
