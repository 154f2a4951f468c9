// readBundleFile: the head first (magic, version, the section table's declared end against the
// file's size), and only then the whole file into memory, then readBundle. A 3 GiB file of
// zeros is refused after reading 28 bytes.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/format.h"

namespace jcf::bundle {
namespace {

ReadResult failure(std::string error) { return ReadResult{std::nullopt, std::move(error)}; }

// Extends `bytes` to the first `count` bytes of the file (count <= the file's size).
bool readPrefix(std::ifstream& in, std::vector<std::uint8_t>& bytes, std::size_t count) {
  const std::size_t have = bytes.size();
  if (count <= have) return true;
  bytes.resize(count);
  return static_cast<bool>(in.read(reinterpret_cast<char*>(bytes.data() + have),
                                   static_cast<std::streamsize>(count - have)));
}

}  // namespace

ReadResult readBundleFile(const std::string& path) {
  // A directory, device or FIFO has no size to trust (a directory "is" 2^63 bytes, /dev/zero
  // never ends): only regular files are read.
  std::error_code ec;
  auto status = std::filesystem::status(path, ec);
  if (ec) return failure("cannot open: " + ec.message());
  if (std::filesystem::is_directory(status)) return failure("is a directory: name a bundle file");
  if (!std::filesystem::is_regular_file(status))
    return failure("is not a regular file (a device, FIFO or socket): name a bundle file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return failure("cannot open");
  const std::streamoff end = in.tellg();
  if (end < 0) return failure("cannot determine the file size");
  const auto size = static_cast<std::uint64_t>(end);
  if (size > std::numeric_limits<std::uint32_t>::max())
    return failure(std::to_string(size) + " bytes is larger than any bundle can be (4 GiB)");
  in.seekg(0);
  std::vector<std::uint8_t> bytes;
  // The fixed header, then the header and section table it declares: each checked against the
  // file's size before more is read.
  if (!readPrefix(
          in, bytes,
          static_cast<std::size_t>(std::min<std::uint64_t>(size, format::kHeaderFixedSize))))
    return failure("read error");
  std::uint64_t headEnd = 0;
  if (std::string e = checkBundleHead(bytes, size, headEnd); !e.empty())
    return failure(std::move(e));
  if (headEnd > bytes.size()) {
    if (!readPrefix(in, bytes, static_cast<std::size_t>(headEnd))) return failure("read error");
    if (std::string e = checkBundleHead(bytes, size, headEnd); !e.empty())
      return failure(std::move(e));
  }
  if (!readPrefix(in, bytes, static_cast<std::size_t>(size))) return failure("read error");
  return readBundle(bytes);
}

}  // namespace jcf::bundle
