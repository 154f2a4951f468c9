#include "jcf/reference/ambient_occlusion.h"

#include <cmath>
#include <numbers>

namespace jcf::reference {
namespace {

// SplitMix64: a deterministic per-pixel stream for the strata rotation.
std::uint64_t splitMix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double unit(std::uint64_t& state) {
  return static_cast<double>(splitMix(state) >> 11) * (1.0 / 9007199254740992.0);
}

// Orthonormal basis around unit n (Duff et al. 2017, branchless).
void basis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  double sign = std::copysign(1.0, n.z);
  double a = -1.0 / (sign + n.z);
  double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

}  // namespace

std::vector<glm::dvec3> cosineHemisphere(int rays, glm::dvec2 rotation) {
  int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(rays)))));
  int rows = std::max(1, (rays + columns - 1) / columns);
  std::vector<glm::dvec3> out;
  out.reserve(static_cast<std::size_t>(rows * columns));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      double u1 = std::fmod((i + 0.5) / rows + rotation.x, 1.0);
      double u2 = std::fmod((j + 0.5) / columns + rotation.y, 1.0);
      double r = std::sqrt(u1);
      double phi = 2.0 * std::numbers::pi * u2;
      out.push_back({r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1))});
    }
  return out;
}

AoImage referenceAmbientOcclusion(const RayTracer& tracer, const PixelCamera& camera,
                                  const AoOptions& options) {
  AoImage image;
  image.width = camera.width();
  image.height = camera.height();
  auto count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  image.occlusion.assign(count, 0.0);
  image.hit.assign(count, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      auto index = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                   static_cast<std::size_t>(x);
      std::optional<Hit> hit = tracer.nearest(camera.pixelRay(x, y));
      if (!hit) continue;
      image.hit[index] = 1;
      std::uint64_t state = options.seed * 0x100000001b3ull + index;
      glm::dvec2 rotation{unit(state), unit(state)};
      glm::dvec3 t, b;
      basis(hit->normal, t, b);
      glm::dvec3 origin = hit->position + hit->normal * options.startOffset;
      std::vector<glm::dvec3> directions = cosineHemisphere(options.rays, rotation);
      int blocked = 0;
      for (const auto& d : directions) {
        glm::dvec3 world = t * d.x + b * d.y + hit->normal * d.z;
        if (tracer.occluded(origin, world, options.radius)) ++blocked;
      }
      image.occlusion[index] =
          static_cast<double>(blocked) / static_cast<double>(directions.size());
    }
  return image;
}

}  // namespace jcf::reference
