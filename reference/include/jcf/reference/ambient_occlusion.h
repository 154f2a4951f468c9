#pragma once
// Ground truth for SSAO (shader_src/post/ssao.frag): per pixel, the visible surface point of the
// exact scene (ray traced, view space, angstrom) and the share of cosine-weighted hemisphere rays
// around its normal that hit a sphere or capped cylinder within `radius`, the same view-space
// radius in angstrom that ssao.frag samples in (SSAO_RADIUS = the JCF `radius`). The value is
// an occlusion in [0, 1] (0 = open, 1 = fully enclosed), what ssao.frag writes to the AO
// buffer and ssao_apply.frag multiplies in as colour * (1 - intensity * occlusion).

#include <cstdint>
#include <vector>

#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"

namespace jcf::reference {

struct AoOptions {
  int rays = 512;       // per pixel, stratified: rounded up to a multiple of `strata`
  double radius = 1.0;  // angstrom (view space)
  // Rays start this far above the surface along the normal (the surface itself is not an
  // occluder; ssao.frag's `bias` plays the same role in depth).
  double startOffset = 1e-6;
  std::uint64_t seed = 1;  // per-pixel rotation of the strata (deterministic)
};

struct AoImage {
  int width = 0, height = 0;
  std::vector<double> occlusion;  // row-major, top row first; 0 on the background
  std::vector<std::uint8_t> hit;  // 1 where the pixel's primary ray hits the molecule
};

// Stratified cosine-weighted directions about +z: a sqrt-ish grid of strata over the unit
// square (u1 -> radius sqrt(u1), u2 -> angle), jittered by `rotation` (Cranley-Patterson
// shift, both components in [0, 1)). Exposed for tests.
std::vector<glm::dvec3> cosineHemisphere(int rays, glm::dvec2 rotation);

// `tracer` holds the scene in the camera's view space (RayTracer::inViewSpace).
AoImage referenceAmbientOcclusion(const RayTracer& tracer, const PixelCamera& camera,
                                  const AoOptions& options);

}  // namespace jcf::reference
