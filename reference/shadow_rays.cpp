#include "jcf/reference/shadow_rays.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace jcf::reference {
namespace {

// Shirley's concentric map: the unit square onto the unit disc, strata kept equal in area.
glm::dvec2 concentricDisc(double u, double v) {
  double a = 2 * u - 1, b = 2 * v - 1;
  if (a == 0 && b == 0) return {0, 0};
  constexpr double kQuarter = std::numbers::pi / 4;
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = kQuarter * (b / a);
  } else {
    r = b;
    phi = 2 * kQuarter - kQuarter * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

// Above the surface by more than the intersection's rounding, far less than a texel.
constexpr double kRayOffset = 1e-7;

}  // namespace

double lightVisibility(const RayTracer& tracer, const glm::dvec3& point, const glm::dvec3& normal,
                       const glm::dvec3& toLight, double distance, const ShadowParams& shadow) {
  if (shadow.mode == ShadowMode::None) return 1;
  glm::dvec3 origin = point + normal * kRayOffset;
  if (shadow.mode == ShadowMode::Hard) return tracer.occluded(origin, toLight, distance) ? 0 : 1;
  // A basis of the disc's plane, perpendicular to the direction of the light's centre.
  glm::dvec3 helper = std::abs(toLight.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 e1 = glm::normalize(glm::cross(toLight, helper));
  glm::dvec3 e2 = glm::cross(toLight, e1);
  double spread = std::tan(shadow.angularRadius);
  bool finite = distance < std::numeric_limits<double>::infinity();
  int n = std::max(shadow.samplesPerSide, 1);
  int visible = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      glm::dvec2 d = concentricDisc((i + 0.5) / n, (j + 0.5) / n);
      // A point light's disc sits at its centre, radius distance x tan: a direction offset.
      glm::dvec3 towards = toLight + spread * (d.x * e1 + d.y * e2);
      double length = glm::length(towards);
      double tMax = finite ? distance * length : distance;
      if (!tracer.occluded(origin, towards / length, tMax)) ++visible;
    }
  return static_cast<double>(visible) / (n * n);
}

}  // namespace jcf::reference
