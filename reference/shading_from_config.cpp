#include "jcf/reference/shading_from_config.h"

#include <cstdlib>
#include <string>

#include "plan/soft_shadow.h"
#include "shaders/embedded_shaders.h"

namespace jcf::reference {
namespace {

glm::dvec3 linear(const Rgb8& c) { return decodeSrgb({c.r, c.g, c.b}); }
glm::dvec3 toVec(const Vec3& v) { return {v.x, v.y, v.z}; }

// `const float AMBIENT = 0.15;` in surface.frag: jcfc never overrides it.
double uberShaderAmbient(std::string& error) {
  auto source = shaders::findShaderSource("surface/surface.frag");
  constexpr std::string_view kKey = "const float AMBIENT = ";
  std::size_t at = source ? source->find(kKey) : std::string_view::npos;
  if (at == std::string_view::npos) {
    error = "surface.frag declares no AMBIENT constant";
    return 0;
  }
  return std::strtod(std::string(source->substr(at + kKey.size(), 32)).c_str(), nullptr);
}

}  // namespace

ShadingFromConfig shadingFromConfig(const Config& config, std::string_view object) {
  ShadingFromConfig out;
  ShadingParams& p = out.params;
  const ShaderDef* shader = nullptr;
  for (const auto& m : config.mapping.objects)
    if (m.object == object) shader = config.findShader(m.shader);
  if (!shader) {
    out.error = "no shader is mapped to " + std::string(object);
    return out;
  }
  if (const auto* basic = std::get_if<BasicProperties>(&shader->properties)) {
    p.smoothness = basic->smoothness;
    p.metallic = basic->metallic;
    if (basic->color) p.albedo = linear(*basic->color);
  } else if (const auto* toon = std::get_if<ToonProperties>(&shader->properties)) {
    p.toon = true;
    p.toonScale = toon->scale;
    p.toonBias = toon->bias;
    p.toonExponent = toon->exponent;
    p.toonSteps = toon->steps;
    p.outlineBias = toon->outline_bias;
    p.outlineColor = linear(toon->color);
    if (toon->albedo) p.albedo = linear(*toon->albedo);
  } else {
    out.error = "shader " + shader->name + " is a post effect";
    return out;
  }
  p.ambient = uberShaderAmbient(out.error);
  for (const Light& light : config.lights) {
    // The light the soft filter stands for (plan/soft_shadow.h), traced as an area light;
    // strength 0 casts nothing (plan::castsShadow).
    ShadowParams shadow;
    if (light.shadow != ShadowType::None && light.strength > 0)
      shadow = {light.shadow == ShadowType::Soft ? ShadowMode::Soft : ShadowMode::Hard,
                light.strength, plan::kSoftLightAngularRadius};
    p.lights.push_back({light.type == LightType::Directional, toVec(light.position),
                        linear(light.color) * light.intensity, shadow});
  }
  return out;
}

}  // namespace jcf::reference
