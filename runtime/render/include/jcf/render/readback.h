#pragma once
// Reading a target back by the name a person knows it by ("scene.color"), for measurements,
// tests and tools. Drawing never goes through names; this only finds the index.

#include <string_view>

#include "jcf/bundle/lookup.h"
#include "jcf/render/renderer.h"

namespace jcf::render {

// Empty (0 x 0) when the bundle has no colour target of that name.
inline TargetImage readTargetNamed(const Renderer& renderer, std::string_view name) {
  return renderer.readTarget(bundle::findTarget(renderer.bundle(), name));
}

}  // namespace jcf::render
