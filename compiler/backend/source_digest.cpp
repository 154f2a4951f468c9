#include "backend/source_digest.h"

#include <cctype>
#include <cstdint>
#include <map>
#include <vector>

#include "jcf/bundle/checksum.h"

namespace jcf::backend {

namespace {

bool isIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// The SPIR-V id in a SPIRV-Cross temporary's name (`_1118`, `hp_copy_897`, `mp_copy_1203`),
// or "" for any other identifier.
std::string_view temporaryId(std::string_view token) {
  for (std::string_view prefix : {"_", "hp_copy_", "mp_copy_"}) {
    if (token.size() <= prefix.size() || token.substr(0, prefix.size()) != prefix) continue;
    const std::string_view digits = token.substr(prefix.size());
    bool all = true;
    for (char c : digits) all = all && std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (all) return digits;
  }
  return {};
}

// The ids SPIRV-Cross names temporaries after shift with any edit of the uber-shaders, though
// the specialized code is the same: each id becomes its rank of first appearance.
void appendNormalized(std::string_view essl, std::map<std::string, std::size_t>& ranks,
                      std::vector<std::uint8_t>& out) {
  std::size_t i = 0;
  while (i < essl.size()) {
    if (!isIdentifierChar(essl[i]) || (i > 0 && isIdentifierChar(essl[i - 1]))) {
      out.push_back(static_cast<std::uint8_t>(essl[i++]));
      continue;
    }
    std::size_t end = i;
    while (end < essl.size() && isIdentifierChar(essl[end])) ++end;
    const std::string_view token = essl.substr(i, end - i);
    const std::string_view id = temporaryId(token);
    std::string replaced(token);
    if (!id.empty()) {
      auto [it, added] = ranks.emplace(std::string(id), ranks.size());
      replaced =
          std::string(token.substr(0, token.size() - id.size())) + "t" + std::to_string(it->second);
    }
    out.insert(out.end(), replaced.begin(), replaced.end());
    i = end;
  }
}

}  // namespace

std::string sourceDigest(std::string_view vertexEssl, std::string_view fragmentEssl) {
  std::vector<std::uint8_t> bytes;
  std::map<std::string, std::size_t> ranks;
  appendNormalized(vertexEssl, ranks, bytes);
  bytes.push_back(0);
  ranks.clear();
  appendNormalized(fragmentEssl, ranks, bytes);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (std::uint8_t b : bundle::sha256(bytes)) {
    hex.push_back(kHex[b >> 4]);
    hex.push_back(kHex[b & 15]);
  }
  return hex;
}

}  // namespace jcf::backend
