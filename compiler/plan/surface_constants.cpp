#include "plan/surface_constants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jcf::plan {
namespace {

namespace id {
constexpr std::uint32_t kOrthographic = 0, kObjectKind = 1, kShading = 2, kPassMode = 3,
                        kWriteNormal = 4;
constexpr std::uint32_t kSmoothness = 10, kMetallic = 11, kAlbedoOverride = 12, kAlbedoR = 13,
                        kAlbedoG = 14, kAlbedoB = 15;
constexpr std::uint32_t kToonScale = 20, kToonBias = 21, kToonExponent = 22,
                        kToonStepsOverNorm = 23, kToonNormOverSteps = 24, kOutlineBias = 25,
                        kOutlineR = 26, kOutlineG = 27, kHullSize = 28, kOutlineB = 29;
constexpr std::uint32_t kLightBase = 40, kLightStride = 10;
}  // namespace id

float f(double v) { return static_cast<float>(v); }

void setAlbedo(Constants& c, const std::optional<Rgb8>& albedo) {
  c[id::kAlbedoOverride] = albedo.has_value();
  if (!albedo) return;
  c[id::kAlbedoR] = toLinear(albedo->r);
  c[id::kAlbedoG] = toLinear(albedo->g);
  c[id::kAlbedoB] = toLinear(albedo->b);
}

void setLights(Constants& c, const Config& config) {
  for (std::size_t slot = 0; slot < config.lights.size(); ++slot) {
    const Light& light = config.lights[slot];
    std::uint32_t base = id::kLightBase + static_cast<std::uint32_t>(slot) * id::kLightStride;
    c[base + 0] = std::int32_t{light.movable ? 2 : 1};
    c[base + 1] = std::int32_t{light.type == LightType::Directional ? 1 : 0};
    if (!light.movable) {
      Vec3 p = light.position;
      if (light.type == LightType::Directional) {
        double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        p = {p.x / len, p.y / len, p.z / len};
      }
      c[base + 2] = f(p.x);
      c[base + 3] = f(p.y);
      c[base + 4] = f(p.z);
      float scale = f(light.intensity);
      c[base + 5] = toLinear(light.color.r) * scale;
      c[base + 6] = toLinear(light.color.g) * scale;
      c[base + 7] = toLinear(light.color.b) * scale;
    }
    c[base + 8] = static_cast<std::int32_t>(light.shadow);
    if (light.shadow != ShadowType::None) c[base + 9] = f(light.strength);
  }
}

}  // namespace

float toLinear(std::uint8_t c) {
  float v = static_cast<float>(c) / 255.0f;
  return v * v;
}

Constants surfaceConstants(const Config& config, std::string_view object, const ShaderDef& shader,
                           SurfacePassMode mode, bool writeNormal) {
  Constants c;
  c[id::kOrthographic] = config.camera.orthographic;
  c[id::kObjectKind] = std::int32_t{object == "connector" ? 1 : 0};
  c[id::kPassMode] = static_cast<std::int32_t>(mode);
  if (mode == SurfacePassMode::Hull) {
    const auto& toon = std::get<ToonProperties>(shader.properties);
    c[id::kHullSize] = f(toon.hull_size);
    c[id::kOutlineR] = toLinear(toon.color.r);
    c[id::kOutlineG] = toLinear(toon.color.g);
    c[id::kOutlineB] = toLinear(toon.color.b);
    return c;
  }
  c[id::kWriteNormal] = writeNormal;
  if (shader.kind == ShaderKind::Basic) {
    const auto& basic = std::get<BasicProperties>(shader.properties);
    c[id::kShading] = std::int32_t{0};
    c[id::kSmoothness] = f(basic.smoothness);
    c[id::kMetallic] = f(basic.metallic);
    setAlbedo(c, basic.color);
  } else {
    const auto& toon = std::get<ToonProperties>(shader.properties);
    c[id::kShading] = std::int32_t{1};
    c[id::kToonScale] = f(toon.scale);
    c[id::kToonBias] = f(toon.bias);
    // A positive exponent below float's normal range would bake as 0 (or a denormal a GPU
    // flushes), and pow(0, 0) is NaN; the smallest normal float gives the same picture.
    c[id::kToonExponent] = std::max(f(toon.exponent), std::numeric_limits<float>::min());
    // Equation 2's normalization (scale + bias)^exponent, computed once here in double.
    double norm = std::pow(toon.scale + toon.bias, toon.exponent);
    c[id::kToonStepsOverNorm] = f(toon.steps / norm);
    c[id::kToonNormOverSteps] = f(norm / toon.steps);
    c[id::kOutlineBias] = f(toon.outline_bias);
    c[id::kOutlineR] = toLinear(toon.color.r);
    c[id::kOutlineG] = toLinear(toon.color.g);
    c[id::kOutlineB] = toLinear(toon.color.b);
    setAlbedo(c, toon.albedo);
  }
  setLights(c, config);
  return c;
}

Constants shadowConstants(std::string_view object, bool orthographic) {
  Constants c;
  c[id::kOrthographic] = orthographic;
  c[id::kObjectKind] = std::int32_t{object == "connector" ? 1 : 0};
  c[id::kPassMode] = static_cast<std::int32_t>(SurfacePassMode::DepthOnly);
  return c;
}

}  // namespace jcf::plan
