#include "plan/surface_constants.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "jcf/bundle/srgb.h"
#include "plan/frame_plan.h"

namespace jcf::plan {
namespace {

// The uber-shaders' constant names (shader_src/surface/*); their ids live only there.
std::string lightConstant(std::size_t slot, const char* what) {
  return "L" + std::to_string(slot) + "_" + what;
}

float f(double v) { return static_cast<float>(v); }

void setAlbedo(Constants& c, const std::optional<Rgb8>& albedo) {
  c["ALBEDO_OVERRIDE"] = albedo.has_value();
  if (!albedo) return;
  c["ALBEDO_R"] = toLinear(albedo->r);
  c["ALBEDO_G"] = toLinear(albedo->g);
  c["ALBEDO_B"] = toLinear(albedo->b);
}

void setLights(Constants& c, const Config& config) {
  for (std::size_t slot = 0; slot < config.lights.size(); ++slot) {
    const Light& light = config.lights[slot];
    c[lightConstant(slot, "SOURCE")] = std::int32_t{light.movable ? 2 : 1};
    c[lightConstant(slot, "TYPE")] = std::int32_t{light.type == LightType::Directional ? 1 : 0};
    if (!light.movable) {
      Vec3 p = light.position;
      if (light.type == LightType::Directional) {
        double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        p = {p.x / len, p.y / len, p.z / len};
      }
      c[lightConstant(slot, "X")] = f(p.x);
      c[lightConstant(slot, "Y")] = f(p.y);
      c[lightConstant(slot, "Z")] = f(p.z);
      float scale = f(light.intensity);
      c[lightConstant(slot, "R")] = toLinear(light.color.r) * scale;
      c[lightConstant(slot, "G")] = toLinear(light.color.g) * scale;
      c[lightConstant(slot, "B")] = toLinear(light.color.b) * scale;
    }
    bool shadow = castsShadow(light);
    c[lightConstant(slot, "SHADOW")] =
        static_cast<std::int32_t>(shadow ? light.shadow : ShadowType::None);
    if (shadow) {
      c[lightConstant(slot, "STRENGTH")] = f(light.strength);
      const std::uint32_t mapSize = shadowMapSize(light);
      c[lightConstant(slot, "SHADOW_TEXEL")] = 1.0f / static_cast<float>(mapSize);
      if (light.shadow == ShadowType::Soft) {
        // The radius in texels follows the map size: the penumbra keeps its width at the molecule.
        c[lightConstant(slot, "SHADOW_RADIUS")] = f(softShadowRadiusTexels(mapSize));
        c[lightConstant(slot, "SHADOW_TAPS")] = std::int32_t{light.shadow_taps};
        c["SHADOW_SOFT_SIN"] = f(std::sin(kSoftLightAngularRadius));
      }
    }
  }
}

}  // namespace

bool castsShadow(const Light& light) {
  return light.shadow != ShadowType::None && light.strength > 0.0;
}

float toLinear(std::uint8_t c) {
  // In double, then rounded once: the same float on every libm that rounds pow within an ulp.
  return static_cast<float>(bundle::srgbToLinear(static_cast<double>(c) / 255.0));
}

Constants surfaceConstants(const Config& config, std::string_view object, const ShaderDef& shader,
                           SurfacePassMode mode, bool writeNormal, bool linearOutput) {
  Constants c;
  c["ORTHOGRAPHIC"] = config.camera.orthographic;
  c["OBJECT_KIND"] = std::int32_t{object == "connector" ? 1 : 0};
  c["PASS_MODE"] = static_cast<std::int32_t>(mode);
  if (msaaSamples(config) > 1) c["EDGE_COVERAGE"] = true;
  if (linearOutput) c["LINEAR_OUTPUT"] = true;
  if (mode == SurfacePassMode::Hull) {
    const auto& toon = std::get<ToonProperties>(shader.properties);
    if (writeNormal) c["WRITE_NORMAL"] = true;  // "no surface" under the outline
    c["HULL_SIZE"] = f(toon.hull_size);
    c["OUTLINE_R"] = toLinear(toon.color.r);
    c["OUTLINE_G"] = toLinear(toon.color.g);
    c["OUTLINE_B"] = toLinear(toon.color.b);
    return c;
  }
  c["WRITE_NORMAL"] = writeNormal;
  if (shader.kind == ShaderKind::Basic) {
    const auto& basic = std::get<BasicProperties>(shader.properties);
    c["SHADING"] = std::int32_t{0};
    c["SMOOTHNESS"] = f(basic.smoothness);
    c["METALLIC"] = f(basic.metallic);
    setAlbedo(c, basic.color);
  } else {
    const auto& toon = std::get<ToonProperties>(shader.properties);
    c["SHADING"] = std::int32_t{1};
    c["TOON_SCALE"] = f(toon.scale);
    c["TOON_BIAS"] = f(toon.bias);
    // A positive exponent below float's normal range would bake as 0 (or a denormal a GPU
    // flushes), and pow(0, 0) is NaN; the smallest normal float gives the same picture.
    c["TOON_EXPONENT"] = std::max(f(toon.exponent), std::numeric_limits<float>::min());
    // Equation 2's normalization (scale + bias)^exponent, computed once here in double.
    double norm = std::pow(toon.scale + toon.bias, toon.exponent);
    c["TOON_STEPS_OVER_NORM"] = f(toon.steps / norm);
    c["TOON_NORM_OVER_STEPS"] = f(norm / toon.steps);
    c["OUTLINE_BIAS"] = f(toon.outline_bias);
    c["OUTLINE_R"] = toLinear(toon.color.r);
    c["OUTLINE_G"] = toLinear(toon.color.g);
    c["OUTLINE_B"] = toLinear(toon.color.b);
    setAlbedo(c, toon.albedo);
  }
  setLights(c, config);
  return c;
}

Constants depthConstants(std::string_view object, bool orthographic) {
  Constants c;
  c["ORTHOGRAPHIC"] = orthographic;
  c["OBJECT_KIND"] = std::int32_t{object == "connector" ? 1 : 0};
  c["PASS_MODE"] = static_cast<std::int32_t>(SurfacePassMode::DepthOnly);
  return c;
}

Constants geometryConstants(const Config& config, std::string_view object, bool normals,
                            double hullSize) {
  Constants c = depthConstants(object, config.camera.orthographic);
  // Every pixel the multisampled colour pass touches, edge pixels included, gets the object's
  // depth: a pixel whose resolved colour is partly the object must not be taken for the
  // background behind it (the DoF far layer would blur that colour into a halo).
  if (msaaSamples(config) > 1) c["EDGE_COVERAGE"] = true;
  if (hullSize > 0) {
    c["PASS_MODE"] = static_cast<std::int32_t>(SurfacePassMode::HullGeometry);
    c["HULL_SIZE"] = f(hullSize);
  } else if (normals) {
    c["PASS_MODE"] = static_cast<std::int32_t>(SurfacePassMode::Geometry);
  }
  return c;
}

}  // namespace jcf::plan
