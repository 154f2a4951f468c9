#pragma once
// Where a sphere's outlines lie in the image, analytically: the image of the circle of points
// on the sphere at which n.v (v towards the eye) equals a given value. n.v = 0 is the
// silhouette, a circle under orthographic projection and an ellipse under perspective; the
// n.v outline (toon `outline_bias` b) covers n.v < b, and the inverted hull of `hull_size` h
// reaches out to the silhouette of the sphere of radius r (1 + h) (atom.vert).

#include <glm/glm.hpp>
#include <vector>

#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"

namespace jcf::reference {

class SphereCurve {
 public:
  // `viewSphere` in view space; nDotV in [0, 1).
  SphereCurve(const Sphere& viewSphere, const PixelCamera& camera, double nDotV,
              int segments = 512);

  // Pixels from image position (x, y) to the curve; negative inside it.
  double signedDistance(double x, double y) const;
  // Whether (x, y) lies within `margin` pixels of the curve's bounding box.
  bool nearBox(double x, double y, double margin) const;
  const std::vector<glm::dvec2>& polygon() const { return polygon_; }

 private:
  std::vector<glm::dvec2> polygon_;
  glm::dvec2 lo_{0.0}, hi_{0.0};
};

// The sphere's silhouette: SphereCurve at n.v = 0.
inline SphereCurve silhouette(const Sphere& viewSphere, const PixelCamera& camera) {
  return SphereCurve(viewSphere, camera, 0.0);
}

}  // namespace jcf::reference
