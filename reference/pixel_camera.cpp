#include "jcf/reference/pixel_camera.h"

namespace jcf::reference {

glm::dmat4 toDmat4(const render::Mat4& m) {
  glm::dmat4 r(0.0);
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) r[c][row] = m[static_cast<std::size_t>(c * 4 + row)];
  return r;
}

PixelCamera::PixelCamera(const render::FrameCamera& camera, bool orthographic, int width,
                         int height)
    : camera_(camera),
      orthographic_(orthographic),
      width_(width),
      height_(height),
      view_(toDmat4(camera.view)),
      projection_(toDmat4(camera.projection)),
      inverseProjection_(glm::inverse(projection_)) {}

PixelCamera PixelCamera::frame(const bundle::CameraData& camera, const render::Scene& scene,
                               int width, int height) {
  // The renderer's aspect, computed in float like Renderer::render.
  float aspect = static_cast<float>(width) / static_cast<float>(height);
  return PixelCamera(render::frameScene(camera, scene, aspect), camera.orthographic, width, height);
}

Ray PixelCamera::ray(double x, double y) const {
  double ndcX = 2 * x / width_ - 1, ndcY = 1 - 2 * y / height_;
  auto unproject = [&](double z) {
    glm::dvec4 p = inverseProjection_ * glm::dvec4(ndcX, ndcY, z, 1);
    return glm::dvec3(p) / p.w;
  };
  glm::dvec3 nearPoint = unproject(-1), farPoint = unproject(1);
  glm::dvec3 direction = glm::normalize(farPoint - nearPoint);
  return {orthographic_ ? nearPoint : glm::dvec3(0.0), direction};
}

glm::dvec3 PixelCamera::project(const glm::dvec3& viewPoint) const {
  glm::dvec4 clip = projection_ * glm::dvec4(viewPoint, 1);
  glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1) * 0.5 * width_, (1 - ndc.y) * 0.5 * height_, 0.5 * ndc.z + 0.5};
}

glm::dvec3 PixelCamera::frameCentre() const {
  return {camera_.frame[0], camera_.frame[1], camera_.frame[2]};
}

}  // namespace jcf::reference
