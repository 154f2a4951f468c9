#pragma once
// How much of a light a surface point sees, by shadow rays against the exact scene: a hard
// shadow is one ray to the light's centre (point) or along its direction (directional); a soft
// shadow is the share of an area light's disc that is unoccluded, the disc having angular
// radius `angularRadius` seen from the shaded point (a point light: a disc at the light facing
// the point; a directional light: a cone of directions).

#include <glm/glm.hpp>

#include "jcf/reference/ray_tracer.h"

namespace jcf::reference {

enum class ShadowMode { None, Hard, Soft };

struct ShadowParams {
  ShadowMode mode = ShadowMode::None;
  double strength = 1;       // 1 = no light in full shadow
  double angularRadius = 0;  // soft: the light disc's angular radius, radians
  int samplesPerSide = 16;   // soft: a samplesPerSide^2 stratified grid over the disc
};

// Visibility in [0, 1]. `toLight` is the unit direction from `point` to the light's centre;
// `distance` how far that centre is (infinity for a directional light); `normal` the unit
// outward normal at `point` (rays start just above the surface).
double lightVisibility(const RayTracer& tracer, const glm::dvec3& point, const glm::dvec3& normal,
                       const glm::dvec3& toLight, double distance, const ShadowParams& shadow);

}  // namespace jcf::reference
