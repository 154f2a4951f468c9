#pragma once
// The scene and configs of the post-effect accuracy tests: a small 3 x 3 x 2 lattice of
// touching atoms with bonds, seen at an angle, so that it has crevices (ambient occlusion) and
// depth (depth of field) at 64 x 64.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "jcf/render/scene.h"

namespace jcf::accuracy {

// `coloured`: the atoms take four element-like colours (depth of field needs texture to blur);
// otherwise all white (ambient occlusion needs a flat colour).
inline render::Scene latticeScene(bool coloured = false) {
  render::Scene s;
  const std::array<std::array<std::uint8_t, 4>, 4> palette{
      {{230, 60, 50, 255}, {60, 90, 230, 255}, {240, 240, 240, 255}, {90, 90, 90, 255}}};
  const std::array<std::uint8_t, 4> white{255, 255, 255, 255};
  constexpr float kSpacing = 1.5f, kRadius = 0.62f, kBond = 0.2f;
  auto at = [&](int i, int j, int k) {
    return std::array<float, 3>{static_cast<float>(i - 1) * kSpacing,
                                static_cast<float>(j - 1) * kSpacing,
                                static_cast<float>(k) * kSpacing - 0.5f * kSpacing};
  };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) {
        auto p = at(i, j, k);
        auto colour = coloured ? palette[static_cast<std::size_t>(i + 2 * j + k) % 4] : white;
        s.atoms.push_back({p[0], p[1], p[2], kRadius, colour});
        const int next[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (const auto& n : next) {
          if (i + n[0] > 2 || j + n[1] > 2 || k + n[2] > 1) continue;
          auto q = at(i + n[0], j + n[1], k + n[2]);
          s.connectors.push_back({p[0], p[1], p[2], kBond, q[0], q[1], q[2], colour, colour});
        }
      }
  s.radius = std::sqrt(2 * kSpacing * kSpacing + 0.25f * kSpacing * kSpacing) + kRadius;
  return s;
}

// A foreground atom in front of a wall of touching atoms in four colours, seen head-on (camera
// direction -z): with the layers the DoF test uses, the atom lies in the near layer and the
// wall in focus, so the near layer's silhouette lies over a sharp, textured background.
inline render::Scene foregroundScene() {
  render::Scene s;
  const std::array<std::array<std::uint8_t, 4>, 4> palette{
      {{230, 60, 50, 255}, {60, 90, 230, 255}, {240, 240, 240, 255}, {90, 90, 90, 255}}};
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      s.atoms.push_back({static_cast<float>(i - 3), static_cast<float>(j - 3), -2.0f, 0.62f,
                         palette[static_cast<std::size_t>(i + 3 * j) % 4]});
  s.atoms.push_back({0.4f, 0.3f, 3.0f, 1.6f, {250, 200, 40, 255}});
  s.radius = std::sqrt(9.0f + 9.0f + 4.0f) + 0.62f;
  return s;
}

// Perspective camera at an angle (or along `direction`); `postShaders` are the post-effect
// definitions (each with a leading comma), `postChain` the post_effects array. overLit: a white
// surface lit so brightly that the scene colour saturates, so that output / colour gives the
// applied occlusion exactly (SSAO); otherwise element colours under two ordinary lights over a grey
// background (DoF).
inline std::string latticeConfig(const std::string& postShaders, const std::string& postChain,
                                 bool overLit = true,
                                 const std::string& direction = "[-1, -0.8, -1.3]") {
  std::string surface = overLit ? R"({"color": [255, 255, 255], "smoothness": 0, "metallic": 0})"
                                : R"({"smoothness": 0.5, "metallic": 0})";
  std::string lights = overLit
                           ? R"([{"type": "directional", "position": [0, 0, 1], "intensity": 50}])"
                           : R"([{"type": "directional", "position": [-1, 1, 1]},
                                    {"type": "directional", "position": [1, -0.5, 1], "intensity": 0.4}])";
  std::string background = overLit ? "[0, 0, 0]" : "[110, 110, 120]";
  return R"({"camera": {"bgcolor": )" + background +
         R"(, "fov": 40, "margin": 1.05, "direction": )" + direction + R"(},
  "mapping": {"atom": "s", "connector": "s", "post_effects": )" +
         postChain + R"(},
  "shaders": [{"name": "s", "shader": "basic", "properties": )" +
         surface + "}" + postShaders + R"(],
  "lights": )" +
         lights + "}";
}

}  // namespace jcf::accuracy
