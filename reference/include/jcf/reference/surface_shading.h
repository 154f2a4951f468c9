#pragma once
// The exact value surface.frag computes for a pixel, in double precision on the exact hit:
// basic (metallic/smoothness GGX) or toon (Equation 2 with the base clamped at 0, `steps`
// bands normalized by (scale + bias)^exponent, the n.v outline), ambient, up to four lights in
// view space, the exact sRGB colour conversions (jcf/bundle/srgb.h, in double) and the
// 8-bit quantization of the RGBA8 target. Shadows are ray-traced (shadow_rays.h), not mapped:
// the reference is what a shadow map approximates.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"
#include "jcf/reference/shadow_rays.h"

namespace jcf::reference {

struct LightParams {
  bool directional = true;
  glm::dvec3 position{0, 0, 1};  // view space, bounding radii; directional: where it comes from
  glm::dvec3 color{1.0};         // linear, times intensity
  ShadowParams shadow;           // light x (1 - strength (1 - visibility)), as surface.frag
};

struct ShadingParams {
  bool toon = false;
  double smoothness = 0.5, metallic = 0;                     // basic
  double toonScale = 0.5, toonBias = 0.5, toonExponent = 1;  // toon: Equation 2
  int toonSteps = 4;
  double outlineBias = 0;            // toon: n.v below it is outline; 0 = none
  glm::dvec3 outlineColor{0.0};      // linear
  std::optional<glm::dvec3> albedo;  // linear; unset = the primitive's colour
  double ambient = 0.15;             // times albedo
  std::vector<LightParams> lights;   // slot order, at most 4
};

// What a pixel shows; `region` changes wherever the shading is discontinuous (another
// primitive or connector half, another toon band of any light, the outline), so that pixels
// whose footprint straddles such a border can be told apart.
struct ShadedSample {
  bool hit = false;
  glm::dvec3 linear{0.0};  // before the display encoding
  std::array<std::uint8_t, 3> display{};
  std::uint64_t region = 0;
  double nDotV = 0;
};

// Exact sRGB encoding, clamp to [0, 1], round to the nearest of 256 levels (what an RGBA8
// target stores).
std::array<std::uint8_t, 3> encodeDisplay(const glm::dvec3& linear);
// The shaders' sRGB -> linear: the exact transfer function of byte / 255.
glm::dvec3 decodeSrgb(const Srgb& c);

// Shading of one surface point; `viewDir` points from the surface towards the eye. Shadows
// are traced against `shadowCaster` (the same scene); without one no light casts any.
ShadedSample shadeHit(const ShadingParams& params, const Hit& hit, const glm::dvec3& viewDir,
                      const PixelCamera& camera, const RayTracer* shadowCaster = nullptr);

struct SurfaceReference {
  const RayTracer* tracer;
  const PixelCamera* camera;
  ShadingParams atom, connector;  // the shading of each scene object
  glm::dvec3 background{0.0};     // linear (bundle::CameraData::background)

  // The image at position (x, y) in pixels (see pixel_camera.h).
  ShadedSample sample(double x, double y) const;
  // Whether every point within `reach` pixels (a 5x5 grid of offsets, spacing reach/2) of (x, y)
  // lies in the same shading region as (x, y) itself.
  bool uniformAround(double x, double y, double reach) const;
};

}  // namespace jcf::reference
