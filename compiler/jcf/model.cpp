#include "jcf/model.h"

namespace jcf {

const ShaderDef* Config::findShader(std::string_view name) const {
  for (const auto& s : shaders)
    if (s.name == name) return &s;
  return nullptr;
}

bool isPostEffect(ShaderKind kind) {
  return kind == ShaderKind::SsaoPost || kind == ShaderKind::DofPost;
}

std::string_view toString(ShaderKind kind) {
  switch (kind) {
    case ShaderKind::Basic:
      return "basic";
    case ShaderKind::Toon:
      return "toon";
    case ShaderKind::SsaoPost:
      return "ssaoPost";
    case ShaderKind::DofPost:
      return "dofPost";
  }
  return "?";
}

std::uint32_t shadowMapSize(const Light& light) {
  if (light.shadow_map) return *light.shadow_map;
  return light.shadow == ShadowType::Hard ? kDefaultHardShadowMap : kDefaultSoftShadowMap;
}

std::string_view toString(LightType type) {
  return type == LightType::Point ? "point" : "directional";
}

std::string_view toString(ShadowType type) {
  switch (type) {
    case ShadowType::None:
      return "none";
    case ShadowType::Hard:
      return "hard";
    case ShadowType::Soft:
      return "soft";
  }
  return "?";
}

std::string_view toString(Resolution resolution) {
  return resolution == Resolution::Full ? "full" : "half";
}

}  // namespace jcf
