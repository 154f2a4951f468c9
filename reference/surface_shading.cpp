#include "jcf/reference/surface_shading.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "jcf/bundle/srgb.h"

namespace jcf::reference {
namespace {

// surface.frag basicBrdf, term by term, in double.
glm::dvec3 basicBrdf(const ShadingParams& p, const glm::dvec3& albedo, const glm::dvec3& n,
                     const glm::dvec3& v, const glm::dvec3& l) {
  constexpr double kPi = std::numbers::pi;
  double perceptual = 1 - p.smoothness;
  double alpha = std::max(perceptual * perceptual, 0.002);
  double alpha2 = alpha * alpha;
  glm::dvec3 h = glm::normalize(l + v);
  double nDotL = std::max(glm::dot(n, l), 0.0);
  double nDotV = std::max(glm::dot(n, v), 1e-4);
  double nDotH = std::max(glm::dot(n, h), 0.0);
  double lDotH = std::max(glm::dot(l, h), 0.0);
  double d = nDotH * nDotH * (alpha2 - 1) + 1;
  double distribution = alpha2 / (kPi * d * d);
  double visibility = 0.5 / (nDotL * std::sqrt(nDotV * nDotV * (1 - alpha2) + alpha2) +
                             nDotV * std::sqrt(nDotL * nDotL * (1 - alpha2) + alpha2) + 1e-5);
  glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), albedo, p.metallic);
  double x = 1 - lDotH;
  glm::dvec3 fresnel = f0 + (1.0 - f0) * (x * x * x * x * x);
  glm::dvec3 diffuse = albedo * (1 - p.metallic);
  return (diffuse + kPi * distribution * visibility * fresnel) * nDotL;
}

// Equation 2 with the base clamped: the band index and the shade it stands for.
struct Band {
  double floorValue;
  double shade;
};
Band toonBand(const ShadingParams& p, double nDotL) {
  double norm = std::pow(p.toonScale + p.toonBias, p.toonExponent);
  double base = std::max(p.toonScale * nDotL + p.toonBias, 0.0);
  double shaped = std::pow(base, p.toonExponent);
  double level = std::floor(p.toonSteps / norm * shaped);
  return {level, norm / p.toonSteps * level};
}

}  // namespace

std::array<std::uint8_t, 3> encodeDisplay(const glm::dvec3& linear) {
  std::array<std::uint8_t, 3> out{};
  for (int i = 0; i < 3; ++i) {
    double v = bundle::linearToSrgb(linear[i]);
    out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(v * 255));
  }
  return out;
}

glm::dvec3 decodeSrgb(const Srgb& c) {
  return {bundle::srgbToLinear(c[0] / 255.0), bundle::srgbToLinear(c[1] / 255.0),
          bundle::srgbToLinear(c[2] / 255.0)};
}

ShadedSample shadeHit(const ShadingParams& p, const Hit& hit, const glm::dvec3& viewDir,
                      const PixelCamera& camera, const RayTracer* shadowCaster) {
  ShadedSample s;
  s.hit = true;
  const glm::dvec3& n = hit.normal;
  s.nDotV = glm::dot(n, viewDir);
  glm::dvec3 albedo = p.albedo ? *p.albedo : decodeSrgb(hit.color);
  glm::dvec3 color = p.ambient * albedo;
  // Region: primitive, connector half (its colour), then one band index per light.
  std::uint64_t region = (hit.kind == PrimitiveKind::Cylinder ? 1ull : 0ull) |
                         (static_cast<std::uint64_t>(hit.index) << 1);
  region = region * 1000003u + (hit.color[0] * 65536u + hit.color[1] * 256u + hit.color[2]);
  for (const LightParams& light : p.lights) {
    glm::dvec3 toLight =
        light.directional
            ? light.position
            : camera.frameCentre() + light.position * camera.frameRadius() - hit.position;
    glm::dvec3 l = glm::normalize(toLight);
    glm::dvec3 lit;
    if (p.toon) {
      Band band = toonBand(p, glm::dot(n, l));
      lit = albedo * band.shade * light.color;
      region = region * 31u + static_cast<std::uint64_t>(band.floorValue + 1);
    } else {
      lit = basicBrdf(p, albedo, n, viewDir, l) * light.color;
    }
    if (shadowCaster && light.shadow.mode != ShadowMode::None) {
      double distance =
          light.directional ? std::numeric_limits<double>::infinity() : glm::length(toLight);
      double visible = lightVisibility(*shadowCaster, hit.position, n, l, distance, light.shadow);
      lit *= 1 - light.shadow.strength * (1 - visible);
    }
    color += lit;
  }
  if (p.toon && p.outlineBias > 0 && s.nDotV < p.outlineBias) {
    color = p.outlineColor;
    region = ~0ull - 1;  // every outline pixel looks the same
  }
  s.linear = color;
  s.display = encodeDisplay(color);
  s.region = region;
  return s;
}

ShadedSample SurfaceReference::sample(double x, double y) const {
  Ray ray = camera->ray(x, y);
  std::optional<Hit> hit = tracer->nearest(ray);
  if (!hit) {
    ShadedSample s;
    s.linear = background;
    s.display = encodeDisplay(background);
    s.region = ~0ull;
    return s;
  }
  const ShadingParams& p = hit->kind == PrimitiveKind::Sphere ? atom : connector;
  return shadeHit(p, *hit, -ray.direction, *camera, tracer);
}

bool SurfaceReference::uniformAround(double x, double y, double reach) const {
  std::uint64_t centre = sample(x, y).region;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if ((dx || dy) && sample(x + dx * reach / 2, y + dy * reach / 2).region != centre)
        return false;
  return true;
}

}  // namespace jcf::reference
