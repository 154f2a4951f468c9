// readBundleFile: whole file into memory (bounded by the format's 32-bit offsets), then readBundle.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"

namespace jcf::bundle {

ReadResult readBundleFile(const std::string& path) {
  // A directory, device or FIFO has no size to trust (a directory "is" 2^63 bytes, /dev/zero
  // never ends): only regular files are read.
  std::error_code ec;
  auto status = std::filesystem::status(path, ec);
  if (ec) return ReadResult{std::nullopt, path + ": cannot open: " + ec.message()};
  if (std::filesystem::is_directory(status))
    return ReadResult{std::nullopt, path + " is a directory: name a bundle file"};
  if (!std::filesystem::is_regular_file(status))
    return ReadResult{std::nullopt, path + " is not a regular file (a device, FIFO or socket)"};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return ReadResult{std::nullopt, path + ": cannot open"};
  std::streamoff end = in.tellg();
  if (end < 0) return ReadResult{std::nullopt, path + ": cannot determine the file size"};
  if (static_cast<std::uint64_t>(end) > std::numeric_limits<std::uint32_t>::max()) {
    return ReadResult{std::nullopt, path + ": " + std::to_string(end) +
                                        " bytes is larger than any bundle can be (4 GiB)"};
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(end));
  in.seekg(0);
  if (!bytes.empty() &&
      !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()))) {
    return ReadResult{std::nullopt, path + ": read error"};
  }
  ReadResult r = readBundle(bytes);
  if (!r.error.empty()) r.error = path + ": " + r.error;
  return r;
}

}  // namespace jcf::bundle
