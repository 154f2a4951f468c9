#pragma once
// Parses JSON text into a DOM plus the source position of every value and every object key,
// addressed by JSON pointer, so later stages can report file:line:column for any node.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <unordered_map>

#include "jcf/diagnostic.h"

namespace jcf {

// Limits that keep a hostile input from costing unbounded memory or time.
inline constexpr std::size_t kMaxDocumentBytes = 4u << 20;  // a JCF is a few kilobytes
inline constexpr std::size_t kMaxNestingDepth = 64;         // a JCF nests 5 levels deep

struct JsonDocument {
  nlohmann::json root;
  std::unordered_map<std::string, SourcePosition> valuePositions;  // pointer -> value start
  std::unordered_map<std::string, SourcePosition> keyPositions;    // pointer -> its key in parent

  // Where to report a problem with `pointer`: the value, else the nearest ancestor that exists.
  SourcePosition positionOf(const std::string& pointer) const;
  SourcePosition keyPositionOf(const std::string& pointer) const;
};

// Returns false (and adds an error to `diagnostics`) when `text` is not a well-formed JSON
// document; duplicate keys are reported as errors but parsing goes on.
bool parseJsonDocument(std::string_view text, const std::string& fileName, JsonDocument& document,
                       Diagnostics& diagnostics);

// RFC 6901 escaping of one reference token ("~" -> "~0", "/" -> "~1").
std::string escapePointerToken(std::string_view token);

}  // namespace jcf
