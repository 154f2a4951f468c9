#include "jcf/render/frame_values.h"

#include <algorithm>
#include <cmath>

namespace jcf::render {
namespace {

using bundle::UniformMeaning;

// Clip [-1, 1] -> texture [0, 1]. No depth bias here: surface.frag offsets the lookup point
// by slope and along the normal, which a constant here cannot do.
Mat4 shadowBias() { return {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0.5f, 1}; }

template <std::size_t N>
UniformValue valueOf(const std::array<float, N>& v) {
  static_assert(N <= 16);
  UniformValue out;
  std::copy(v.begin(), v.end(), out.floats.begin());
  out.size = N;
  return out;
}

UniformValue valueOf(float x, float y) { return valueOf(std::array<float, 2>{x, y}); }

const bundle::RuntimeLight* findLight(const std::vector<bundle::RuntimeLight>& lights,
                                      std::uint32_t slot) {
  for (const auto& l : lights)
    if (l.slot == slot) return &l;
  return nullptr;
}

LightView lightView(const bundle::RuntimeLight& light, const FrameCamera& camera) {
  const std::array<float, 3> centre{camera.frame[0], camera.frame[1], camera.frame[2]};
  float r = camera.frame[3] * 1.05f;
  std::array<float, 3> p = light.position;
  float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  std::array<float, 3> up =
      std::abs(p[1]) > 0.99f * len ? std::array<float, 3>{1, 0, 0} : std::array<float, 3>{0, 1, 0};
  LightView v;
  if (light.kind == bundle::LightKind::Directional) {
    std::array<float, 3> eye{centre[0] + p[0] / len * 2 * r, centre[1] + p[1] / len * 2 * r,
                             centre[2] + p[2] / len * 2 * r};
    v.view = lookAt(eye, centre, up);
    v.projection = orthographic(r, r, r, 3 * r);
  } else {
    float distance = len * camera.frame[3];
    std::array<float, 3> eye{centre[0] + p[0] * camera.frame[3], centre[1] + p[1] * camera.frame[3],
                             centre[2] + p[2] * camera.frame[3]};
    v.view = lookAt(eye, centre, up);
    float tanHalf = std::tan(std::asin(std::min(0.999f, r / distance)));
    v.projection = perspective(tanHalf, 1, std::max(distance - r, 1e-3f * distance), distance + r);
  }
  return v;
}

}  // namespace

std::map<std::uint32_t, LightView> shadowLightViews(const std::vector<bundle::RuntimeLight>& lights,
                                                    const FrameCamera& camera) {
  std::map<std::uint32_t, LightView> out;
  for (const auto& light : lights)
    if (light.castsShadow) out[light.slot] = lightView(light, camera);
  return out;
}

UniformValue uniformValue(const bundle::UniformSlot& uniform, const bundle::Pass& pass,
                          const FrameValues& frame) {
  const FrameCamera& camera = frame.camera;
  const LightView* viewpoint = nullptr;
  if (pass.lightSlot >= 0) {
    auto it = frame.lightViews.find(static_cast<std::uint32_t>(pass.lightSlot));
    if (it == frame.lightViews.end()) return {};
    viewpoint = &it->second;
  }
  switch (uniform.meaning) {
    case UniformMeaning::ModelView:
      return valueOf(viewpoint ? multiply(viewpoint->view, camera.view) : camera.view);
    case UniformMeaning::Projection:
      return valueOf(viewpoint ? viewpoint->projection : camera.projection);
    case UniformMeaning::MoleculeFrame:
      return valueOf(camera.frame);
    case UniformMeaning::DrawnSphere:
      return valueOf(std::array<float, 4>{camera.frame[0], camera.frame[1], camera.frame[2],
                                          camera.drawnRadius});
    case UniformMeaning::NearFar:
      return valueOf(camera.nearPlane, camera.farPlane);
    case UniformMeaning::ProjectionScale:
      return valueOf(camera.projScale[0], camera.projScale[1]);
    case UniformMeaning::TexelSize: {
      if (uniform.argument >= frame.targetSizes.size()) return {};
      const auto& size = frame.targetSizes[uniform.argument];
      return valueOf(1.0f / static_cast<float>(size[0]), 1.0f / static_cast<float>(size[1]));
    }
    case UniformMeaning::LightPosition:
    case UniformMeaning::LightColor: {
      const bundle::RuntimeLight* light = findLight(frame.lights, uniform.argument);
      if (!light) return {};
      const auto& v =
          uniform.meaning == UniformMeaning::LightPosition ? light->position : light->color;
      return valueOf(v);
    }
    case UniformMeaning::ShadowMatrix: {
      auto it = frame.lightViews.find(uniform.argument);
      if (it == frame.lightViews.end()) return {};
      return valueOf(multiply(shadowBias(), multiply(it->second.projection, it->second.view)));
    }
  }
  return {};
}

}  // namespace jcf::render
