#pragma once
// The small scene of the shading and shadow accuracy tests (tests/accuracy) and of the quality
// bench's shadow sweep: four spheres of different sizes and colours, one partly in front of
// another, and (optionally) a two-coloured connector between two of them.

#include <array>
#include <cstdint>

#include "jcf/render/scene.h"

namespace jcf::reference {

inline render::Scene smallScene(bool withConnector) {
  render::Scene s;
  const std::array<std::uint8_t, 4> red{230, 60, 50, 255}, blue{60, 90, 220, 255},
      white{250, 250, 250, 255}, grey{144, 144, 144, 255};
  s.atoms.push_back({-1.6f, 0.0f, 0.0f, 0.9f, red});
  s.atoms.push_back({1.4f, 0.3f, -0.5f, 1.1f, blue});
  s.atoms.push_back({0.0f, 1.6f, 0.6f, 0.6f, white});
  s.atoms.push_back({0.3f, -1.2f, 0.9f, 0.7f, grey});  // partly in front of the blue one
  if (withConnector) s.connectors.push_back({-1.6f, 0, 0, 0.3f, 1.4f, 0.3f, -0.5f, red, blue});
  s.radius = 2.65f;
  return s;
}

}  // namespace jcf::reference
