#pragma once
// Primary rays through image positions, in the GPU camera's view space: the same
// render::frameScene() framing, projection and aspect the renderer uses, and the same rays the
// impostor shaders cast (from the eye under perspective, along -z from the near plane under
// orthographic projection). Image positions are in pixels from the top-left corner, x right,
// y down (readOutput()'s order): pixel (i, j) covers [i, i+1) x [j, j+1), its centre is
// (i + 0.5, j + 0.5), which is where the rasterizer samples it.

#include <glm/glm.hpp>

#include "jcf/bundle/bundle.h"
#include "jcf/reference/ray_tracer.h"
#include "jcf/render/camera.h"
#include "jcf/render/scene.h"

namespace jcf::reference {

class PixelCamera {
 public:
  PixelCamera(const render::FrameCamera& camera, bool orthographic, int width, int height);
  // Frames `scene` exactly as Renderer::render does for a width x height output.
  static PixelCamera frame(const bundle::CameraData& camera, const render::Scene& scene, int width,
                           int height);

  Ray ray(double x, double y) const;
  Ray pixelRay(int i, int j) const { return ray(i + 0.5, j + 0.5); }
  // View-space point -> (x, y) image position in pixels and window depth z in [0, 1].
  glm::dvec3 project(const glm::dvec3& viewPoint) const;

  int width() const { return width_; }
  int height() const { return height_; }
  bool orthographic() const { return orthographic_; }
  const render::FrameCamera& camera() const { return camera_; }
  const glm::dmat4& view() const { return view_; }  // world -> view
  const glm::dmat4& projection() const { return projection_; }
  // The molecule centre in view space and the bounding radius: lights are placed in these
  // units (uFrame in surface.frag).
  glm::dvec3 frameCentre() const;
  double frameRadius() const { return camera_.frame[3]; }

 private:
  render::FrameCamera camera_;
  bool orthographic_;
  int width_, height_;
  glm::dmat4 view_, projection_, inverseProjection_;
};

glm::dmat4 toDmat4(const render::Mat4& m);

}  // namespace jcf::reference
