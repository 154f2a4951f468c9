#pragma once
// Finding bundle elements by name, for tools and tests that start from what a person typed
// ("scene.color"). The runtime itself never looks anything up by name: passes hold indices.

#include <string_view>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// The index of the target / program called `name`, or kNoIndex.
inline std::uint32_t findTarget(const Bundle& b, std::string_view name) {
  for (std::size_t i = 0; i < b.targets.size(); ++i)
    if (b.targets[i].name == name) return static_cast<std::uint32_t>(i);
  return kNoIndex;
}

inline std::uint32_t findProgram(const Bundle& b, std::string_view name) {
  for (std::size_t i = 0; i < b.programs.size(); ++i)
    if (b.programs[i].name == name) return static_cast<std::uint32_t>(i);
  return kNoIndex;
}

// The target with role Output (validateBundle requires exactly one), or kNoIndex.
inline std::uint32_t outputTarget(const Bundle& b) {
  for (std::size_t i = 0; i < b.targets.size(); ++i)
    if (b.targets[i].role == TargetRole::Output) return static_cast<std::uint32_t>(i);
  return kNoIndex;
}

}  // namespace jcf::bundle
