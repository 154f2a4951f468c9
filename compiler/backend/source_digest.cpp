#include "backend/source_digest.h"

#include <cstdint>
#include <vector>

#include "jcf/bundle/checksum.h"

namespace jcf::backend {

std::string sourceDigest(std::string_view vertexEssl, std::string_view fragmentEssl) {
  std::vector<std::uint8_t> bytes(vertexEssl.begin(), vertexEssl.end());
  bytes.push_back(0);
  bytes.insert(bytes.end(), fragmentEssl.begin(), fragmentEssl.end());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (std::uint8_t b : bundle::sha256(bytes)) {
    hex.push_back(kHex[b >> 4]);
    hex.push_back(kHex[b & 15]);
  }
  return hex;
}

}  // namespace jcf::backend
