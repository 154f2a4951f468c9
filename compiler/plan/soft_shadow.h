#pragma once
// The light a "soft" shadow stands for, shared by the planner (the filter's radius and taps)
// and the ray-traced reference (the area light it is held against): docs/accuracy.md
// "Shadows". Header-only and dependency-free so that the reference can include it.

#include <cmath>
#include <cstdint>

namespace jcf::plan {

inline constexpr std::uint32_t kShadowMapSize = 1024;
// The maps span 2.1 bounding radii R (runtime lightView: the bounding sphere x 1.05).
inline constexpr double kShadowMapSpanInRadii = 2.1;
// A light disc of this angular radius (radians), seen across a quarter of the bounding radius
// from occluder to receiver, throws a penumbra of half-width tan(a) R / 4: the PCF radius.
inline constexpr double kSoftLightAngularRadius = 0.05;
inline constexpr double kSoftOccluderDistanceInRadii = 0.25;
// Bilinear comparisons of the soft filter, at most 16 (chosen by measurement, docs/accuracy.md).
inline constexpr std::int32_t kSoftShadowTaps = 6;

// The soft filter's Vogel-disc radius in shadow-map texels: 6.1 at the defaults.
inline double softShadowRadiusTexels() {
  return std::tan(kSoftLightAngularRadius) * kSoftOccluderDistanceInRadii * kShadowMapSize /
         kShadowMapSpanInRadii;
}

}  // namespace jcf::plan
