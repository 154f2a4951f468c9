#pragma once
// How large a target is, in texels and in bytes, for an output of a given size: what the
// runtime allocates (and bounds) and what the budget's traffic model prices.

#include <algorithm>
#include <array>
#include <cstdint>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// A square fixedSize when > 0 (shadow maps), else the output divided by sizeDivisor, at least 1.
inline std::array<std::uint32_t, 2> targetExtent(const Target& t, std::uint32_t width,
                                                 std::uint32_t height) {
  if (t.fixedSize > 0) return {t.fixedSize, t.fixedSize};
  const std::uint32_t d = std::max<std::uint32_t>(1, t.sizeDivisor);
  return {std::max<std::uint32_t>(1, width / d), std::max<std::uint32_t>(1, height / d)};
}

// Every texel of every sample.
inline std::uint64_t targetBytes(const Target& t, std::uint32_t width, std::uint32_t height) {
  const auto [w, h] = targetExtent(t, width, height);
  return std::uint64_t{w} * h * bytesPerTexel(t.format) * std::max<std::uint32_t>(1, t.samples);
}

}  // namespace jcf::bundle
