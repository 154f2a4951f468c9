#include "jcf/reference/near_band.h"

#include <algorithm>

namespace jcf::reference {

std::vector<std::uint8_t> nearLayerPixels(const PixelCamera& camera, const RayTracer& tracer,
                                          double tr1) {
  const double n = camera.camera().nearPlane, f = camera.camera().farPlane;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(camera.width() * camera.height()), 0);
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      auto hit = tracer.nearest(camera.pixelRay(x, y));
      if (!hit) continue;
      // View space looks down -z: the depth the shaders linearize is -z, not the ray length.
      double t = (-hit->position.z - n) / (f - n);
      out[static_cast<std::size_t>(y * camera.width() + x)] = t < tr1 ? 1 : 0;
    }
  return out;
}

std::vector<std::uint8_t> borderBand(const std::vector<std::uint8_t>& inside, int width, int height,
                                     int radius) {
  std::vector<std::uint8_t> band(inside.size(), 0);
  auto at = [&](int x, int y) { return inside[static_cast<std::size_t>(y * width + x)] != 0; };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      bool seenIn = false, seenOut = false;
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
          if (dx * dx + dy * dy > radius * radius) continue;
          int sx = std::clamp(x + dx, 0, width - 1), sy = std::clamp(y + dy, 0, height - 1);
          (at(sx, sy) ? seenIn : seenOut) = true;
        }
      band[static_cast<std::size_t>(y * width + x)] = seenIn && seenOut ? 1 : 0;
    }
  return band;
}

}  // namespace jcf::reference
