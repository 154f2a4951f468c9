#pragma once
// What the renderer draws: instanced atoms (spheres) and connectors (capped cylinders), in
// angstrom, with sRGB colours. Filled from a molecule by the app (jcf-render) or by tests.

#include <array>
#include <cstdint>
#include <vector>

namespace jcf::render {

struct AtomInstance {
  float x, y, z, radius;
  std::array<std::uint8_t, 4> color;  // sRGB, alpha unused
};

struct ConnectorInstance {
  float ax, ay, az, radius;  // end A and the cylinder radius
  float bx, by, bz;
  std::array<std::uint8_t, 4> colorA, colorB;
};

struct Scene {
  std::vector<AtomInstance> atoms;
  std::vector<ConnectorInstance> connectors;
  // Bounding sphere of everything drawn (the camera frames it).
  float centerX = 0, centerY = 0, centerZ = 0, radius = 1;
};

}  // namespace jcf::render
