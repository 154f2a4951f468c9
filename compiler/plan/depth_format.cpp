#include "plan/depth_format.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace jcf::plan {

double sceneDepth16Step(const Camera& camera) {
  constexpr double level = 1.0 / 65535.0;
  constexpr double slack = 1.05;  // camera.cpp's near/far around the drawn sphere
  if (camera.orthographic) return 2 * slack * level;
  const double halfFov = camera.fov * std::numbers::pi / 360.0;
  const double distance = camera.margin / std::sin(halfFov);
  const double nearPlane = std::max(distance - slack, distance * 1e-3);
  const double farPlane = distance + slack;
  // d(depth)/dz = near * far / ((far - near) z^2): at z = far one level spans this much.
  return level * farPlane * (farPlane - nearPlane) / nearPlane;
}

bundle::TargetFormat sceneDepthFormat(const Camera& camera) {
  return sceneDepth16Step(camera) <= kMaxDepth16Step ? bundle::TargetFormat::Depth16
                                                     : bundle::TargetFormat::Depth24;
}

bundle::TargetFormat shadowMapFormat(const Light& light) {
  return light.type == LightType::Directional ? bundle::TargetFormat::Depth16
                                              : bundle::TargetFormat::Depth24;
}

}  // namespace jcf::plan
