#include "jcf/reference/sphere_outline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace jcf::reference {
namespace {

// cos of the angle, around the axis towards the eye, at which n.v = nDotV. Orthographic: v is
// +z everywhere, so n.v = cos. Perspective (eye at the origin, centre at distance D):
// n.v = (D cos - r) / |c + r n|, which rises monotonically from 0 at cos = r/D to 1 at 1.
double polarCosine(const Sphere& s, bool orthographic, double nDotV) {
  if (orthographic) return nDotV;
  double d = glm::length(s.centre), r = s.radius;
  auto f = [&](double x) { return (d * x - r) / std::sqrt(d * d + r * r - 2 * d * r * x); };
  double lo = r / d, hi = 1;
  for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) {
    double mid = 0.5 * (lo + hi);
    (f(mid) < nDotV ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double segmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  glm::dvec2 ab = b - a;
  double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

}  // namespace

SphereCurve::SphereCurve(const Sphere& s, const PixelCamera& camera, double nDotV, int segments) {
  glm::dvec3 axis =
      camera.orthographic() ? glm::dvec3(0, 0, 1) : -glm::normalize(s.centre);  // towards eye
  glm::dvec3 helper = std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  glm::dvec3 e1 = glm::normalize(glm::cross(helper, axis)), e2 = glm::cross(axis, e1);
  double c = polarCosine(s, camera.orthographic(), nDotV), sn = std::sqrt(1 - c * c);
  lo_ = glm::dvec2(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (int i = 0; i < segments; ++i) {
    double psi = 2 * std::numbers::pi * i / segments;
    glm::dvec3 n = axis * c + sn * (e1 * std::cos(psi) + e2 * std::sin(psi));
    glm::dvec2 p(camera.project(s.centre + s.radius * n));
    polygon_.push_back(p);
    lo_ = glm::min(lo_, p);
    hi_ = glm::max(hi_, p);
  }
}

double SphereCurve::signedDistance(double x, double y) const {
  glm::dvec2 p(x, y);
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
    const glm::dvec2 &a = polygon_[i], &b = polygon_[j];
    best = std::min(best, segmentDistance(p, a, b));
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside ? -best : best;
}

bool SphereCurve::nearBox(double x, double y, double margin) const {
  return x >= lo_.x - margin && x <= hi_.x + margin && y >= lo_.y - margin && y <= hi_.y + margin;
}

}  // namespace jcf::reference
