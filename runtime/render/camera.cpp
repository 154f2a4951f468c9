#include "jcf/render/camera.h"

#include <algorithm>
#include <cmath>

namespace jcf::render {
namespace {

using Vec3 = std::array<float, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
float dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 normalized(const Vec3& v) {
  float l = std::sqrt(dot(v, v));
  return l > 0 ? Vec3{v[0] / l, v[1] / l, v[2] / l} : Vec3{0, 0, -1};
}

}  // namespace

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  return r;
}

Mat4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  Vec3 f = normalized(sub(target, eye));
  Vec3 s = normalized(cross(f, up));
  Vec3 u = cross(s, f);
  return {s[0], u[0], -f[0], 0, s[1],         u[1],         -f[1],       0,
          s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 perspective(float tanHalfFovY, float aspect, float n, float f) {
  Mat4 m{};
  m[0] = 1 / (tanHalfFovY * aspect);
  m[5] = 1 / tanHalfFovY;
  m[10] = -(f + n) / (f - n);
  m[11] = -1;
  m[14] = -2 * f * n / (f - n);
  return m;
}

Mat4 orthographic(float halfWidth, float halfHeight, float n, float f) {
  Mat4 m{};
  m[0] = 1 / halfWidth;
  m[5] = 1 / halfHeight;
  m[10] = -2 / (f - n);
  m[14] = -(f + n) / (f - n);
  m[15] = 1;
  return m;
}

float drawnRadius(const Scene& scene, float hullReach) {
  if (hullReach <= 0) return scene.radius;
  // The scene's radius bounds the objects' own surfaces; a pass reaching hullReach times an
  // object's radius outside it adds at most that much for the largest object.
  float largest = 0;
  for (const AtomInstance& a : scene.atoms) largest = std::max(largest, a.radius);
  for (const ConnectorInstance& c : scene.connectors) largest = std::max(largest, c.radius);
  return scene.radius + hullReach * largest;
}

FrameCamera frameScene(const bundle::CameraData& camera, const Scene& scene, float aspect) {
  FrameCamera out;
  // r: the atoms, which lights and shadow maps are placed around; drawn: all that is drawn,
  // hulls included, which the view and the depth range must hold.
  float r = std::max(scene.radius, 1e-4f);
  float drawn = std::max(drawnRadius(scene, camera.hullReach), r);
  float framed = drawn * camera.margin;
  float tanHalf = std::tan(camera.fovDegrees * 3.14159265f / 360.0f);
  // The sphere must fit the narrower side of the image.
  float tanNarrow = aspect < 1 ? tanHalf * aspect : tanHalf;
  float distance = camera.orthographic ? 3 * drawn : framed / std::sin(std::atan(tanNarrow));
  Vec3 centre{scene.centerX, scene.centerY, scene.centerZ};
  Vec3 dir = normalized(camera.direction);
  Vec3 eye{centre[0] - dir[0] * distance, centre[1] - dir[1] * distance,
           centre[2] - dir[2] * distance};
  out.view = lookAt(eye, centre, camera.up);
  // Tight around the drawn sphere, with a little slack so the outermost surfaces are not
  // clipped.
  out.nearPlane = std::max(distance - 1.05f * drawn, distance * 1e-3f);
  out.farPlane = distance + 1.05f * drawn;
  if (camera.orthographic) {
    float halfH = aspect < 1 ? framed / aspect : framed;
    float halfW = halfH * aspect;
    out.projection = orthographic(halfW, halfH, out.nearPlane, out.farPlane);
    out.projScale = {halfW, halfH};
  } else {
    out.projection = perspective(tanHalf, aspect, out.nearPlane, out.farPlane);
    out.projScale = {tanHalf * aspect, tanHalf};
  }
  out.frame = {0, 0, -distance, r};
  out.drawnRadius = drawn;
  return out;
}

bundle::CameraData zoomed(const bundle::CameraData& camera, float zoom) {
  bundle::CameraData out = camera;
  // Both distances frameScene derives (the eye's, the orthographic half extent) are linear in
  // the margin.
  out.margin = camera.margin / zoom;
  return out;
}

FrameCamera jitterLens(const FrameCamera& camera, bool orthographic, float dx, float dy,
                       float focusDistance) {
  if (orthographic || (dx == 0 && dy == 0) || focusDistance <= 0) return camera;
  FrameCamera out = camera;
  // View space of the moved eye: translate by -d after the original view.
  Mat4 shift{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -dx, -dy, 0, 1};
  out.view = multiply(shift, camera.view);
  // ndc.x = m0 * (x - dx) / -z - m8: m8 = -m0 * dx / focusDistance keeps the focus plane fixed.
  out.projection[8] -= camera.projection[0] * dx / focusDistance;
  out.projection[9] -= camera.projection[5] * dy / focusDistance;
  out.frame[0] -= dx;
  out.frame[1] -= dy;
  return out;
}

}  // namespace jcf::render
