// gzip data -> text in memory, with a cap on the decompressed size. gemmi's own .gz reading
// trusts the size stored in the gzip trailer (and allows 3 GiB), so we inflate ourselves: the
// input is already bounded by readFileLimited, and a "zip bomb" stops at the cap.
#include <zlib.h>

#include <algorithm>
#include <string>

#include "text_util.hpp"

namespace jcf::molecule::detail {

std::string gunzip(std::string_view data, std::size_t limit, std::string& out) {
  out.clear();
  z_stream z{};
  // 16 + MAX_WBITS: gzip wrapper only (no raw deflate or zlib streams).
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) return "cannot start zlib";
  std::size_t consumed = 0;
  constexpr std::size_t kChunk = 1 << 16;
  std::string error;
  int rc = Z_OK;
  while (true) {
    // Feed at most 1 GiB per call: avail_in is 32-bit.
    const std::size_t feed = std::min<std::size_t>(data.size() - consumed, std::size_t{1} << 30);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + consumed));
    z.avail_in = static_cast<uInt>(feed);
    const std::size_t before = out.size();
    out.resize(before + kChunk);
    z.next_out = reinterpret_cast<Bytef*>(out.data() + before);
    z.avail_out = static_cast<uInt>(kChunk);
    rc = inflate(&z, Z_NO_FLUSH);
    consumed += feed - z.avail_in;
    out.resize(before + (kChunk - z.avail_out));
    if (out.size() > limit) {
      error = "decompresses to more than " + std::to_string(limit >> 20) +
              " MiB; decompress it yourself and split it";
      break;
    }
    if (rc == Z_STREAM_END) {
      // Concatenated gzip members (as `cat a.gz b.gz` makes) are one file to gunzip.
      if (consumed < data.size() && isGzip(data.substr(consumed))) {
        inflateReset(&z);
        continue;
      }
      break;
    }
    if (rc == Z_BUF_ERROR && z.avail_in == 0 && consumed == data.size()) {
      error = "gzip data is truncated; download the file again";
      break;
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      error = std::string("gzip data is corrupt (") + (z.msg ? z.msg : "zlib error") +
              "); download the file again";
      break;
    }
  }
  inflateEnd(&z);
  if (!error.empty()) out.clear();
  return error;
}

}  // namespace jcf::molecule::detail
