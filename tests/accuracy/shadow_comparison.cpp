#include "shadow_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "frame_reference.h"

namespace jcf::accuracy {
namespace {

int channelError(const std::array<int, 3>& gpu, const std::array<std::uint8_t, 3>& ref,
                 double& squares) {
  int worst = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    int e = std::abs(gpu[i] - ref[i]);
    squares += double(e) * e;
    worst = std::max(worst, e);
  }
  return worst;
}

}  // namespace

ShadowComparison compareShadows(const GpuFrame& frame, const render::Scene& scene,
                                std::string& error) {
  ShadowComparison c;
  auto ref = referenceOf(frame, scene, error);
  if (!ref) return c;
  const reference::SurfaceReference& shadowed = ref->surfaces;
  reference::SurfaceReference unshadowed = shadowed;
  for (auto* p : {&unshadowed.atom, &unshadowed.connector})
    for (auto& light : p->lights) light.shadow.mode = reference::ShadowMode::None;
  double squares = 0, squaresUnshadowed = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      std::array<int, 3> gpu = frame.pixel(x, y);
      c.maxError = std::max(c.maxError,
                            channelError(gpu, shadowed.sample(x + 0.5, y + 0.5).display, squares));
      channelError(gpu, unshadowed.sample(x + 0.5, y + 0.5).display, squaresUnshadowed);
    }
  double values = 3.0 * frame.width * frame.height;
  c.rmse = std::sqrt(squares / values);
  c.rmseUnshadowed = std::sqrt(squaresUnshadowed / values);
  return c;
}

LitDifference litDifference(const GpuFrame& a, const GpuFrame& b, const render::Scene& scene,
                            std::size_t slot, double minNDotL) {
  LitDifference d;
  auto camera = reference::PixelCamera::frame(a.bundle.camera, scene, a.width, a.height);
  auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
  const Light& light = a.config.lights.at(slot);
  glm::dvec3 position(light.position.x, light.position.y, light.position.z);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      auto hit = tracer.nearest(camera.ray(x + 0.5, y + 0.5));
      if (!hit) continue;
      glm::dvec3 l = light.type == LightType::Directional
                         ? glm::normalize(position)
                         : glm::normalize(camera.frameCentre() + position * camera.frameRadius() -
                                          hit->position);
      if (glm::dot(hit->normal, l) <= minNDotL) continue;
      ++d.pixels;
      std::array<int, 3> pa = a.pixel(x, y), pb = b.pixel(x, y);
      int e = 0;
      for (std::size_t i = 0; i < 3; ++i) e = std::max(e, std::abs(pa[i] - pb[i]));
      if (e) ++d.differing;
      d.maxError = std::max(d.maxError, e);
    }
  return d;
}

}  // namespace jcf::accuracy
