#pragma once
// The light a "soft" shadow stands for, shared by the planner (the filter's radius and taps)
// and the ray-traced reference (the area light it is held against): docs/accuracy.md
// "Shadows". Header-only and dependency-free so that the reference can include it.

#include <cmath>
#include <cstdint>

namespace jcf::plan {

// The maps span 2.1 bounding radii R (runtime lightView: the bounding sphere x 1.05).
inline constexpr double kShadowMapSpanInRadii = 2.1;
// A light disc of this angular radius (radians), seen across a quarter of the bounding radius
// from occluder to receiver, throws a penumbra of half-width tan(a) R / 4: the PCF radius.
inline constexpr double kSoftLightAngularRadius = 0.05;
inline constexpr double kSoftOccluderDistanceInRadii = 0.25;

// The soft filter's Vogel-disc radius in texels of a `mapSize` map: the penumbra stays the
// same width at the molecule whatever the map size (6.1 texels at 1024).
inline double softShadowRadiusTexels(std::uint32_t mapSize) {
  return std::tan(kSoftLightAngularRadius) * kSoftOccluderDistanceInRadii * mapSize /
         kShadowMapSpanInRadii;
}

}  // namespace jcf::plan
