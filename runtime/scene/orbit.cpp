#include "jcf/scene/orbit.h"

#include <cmath>

namespace jcf::scene {
namespace {

using Vec3 = std::array<float, 3>;
using Mat3 = std::array<Vec3, 3>;  // rows

// Rotation by `angle` about the unit `axis` (Rodrigues).
Mat3 rotation(const Vec3& axis, float angle) {
  const float c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const float x = axis[0], y = axis[1], z = axis[2];
  return {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
           {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
           {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

struct Turn {
  Mat3 m;
  Vec3 centre;
  void apply(float& x, float& y, float& z) const {
    const Vec3 d{x - centre[0], y - centre[1], z - centre[2]};
    x = centre[0] + m[0][0] * d[0] + m[0][1] * d[1] + m[0][2] * d[2];
    y = centre[1] + m[1][0] * d[0] + m[1][1] * d[1] + m[1][2] * d[2];
    z = centre[2] + m[2][0] * d[0] + m[2][1] * d[1] + m[2][2] * d[2];
  }
};

}  // namespace

render::Scene orbited(const render::Scene& scene, const render::Mat4& view, float yaw,
                      float pitch) {
  if (yaw == 0 && pitch == 0) return scene;
  // The view matrix is column-major; its first two rows are the camera's right and up axes in
  // world space.
  const Vec3 right{view[0], view[4], view[8]}, up{view[1], view[5], view[9]};
  const Turn turn{multiply(rotation(right, pitch), rotation(up, yaw)),
                  {scene.centerX, scene.centerY, scene.centerZ}};
  render::Scene out = scene;
  for (auto& a : out.atoms) turn.apply(a.x, a.y, a.z);
  for (auto& c : out.connectors) {
    turn.apply(c.ax, c.ay, c.az);
    turn.apply(c.bx, c.by, c.bz);
  }
  return out;
}

}  // namespace jcf::scene
