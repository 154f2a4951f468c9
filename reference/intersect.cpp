#include <algorithm>
#include <cmath>
#include <limits>

#include "jcf/reference/ray_tracer.h"

namespace jcf::reference {

std::optional<Span> intersect(const Sphere& s, const Ray& ray) {
  glm::dvec3 oc = ray.origin - s.centre;
  double b = glm::dot(oc, ray.direction);
  double h = b * b - (glm::dot(oc, oc) - s.radius * s.radius);
  if (h < 0) return std::nullopt;
  double root = std::sqrt(h);
  auto at = [&](double t) { return PrimitiveHit{t, (oc + ray.direction * t) / s.radius, false}; };
  return Span{at(-b - root), at(-b + root)};
}

// The infinite cylinder's interval intersected with the slab between the two cap planes: the
// same flat-capped solid surface.frag's rayCylinder draws, but with both of its surfaces.
std::optional<Span> intersect(const Cylinder& c, const Ray& ray) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  glm::dvec3 axis = c.b - c.a;
  double len = glm::length(axis);
  if (len <= 0) return std::nullopt;
  glm::dvec3 u = axis / len;
  glm::dvec3 oc = ray.origin - c.a;
  double du = glm::dot(ray.direction, u), ou = glm::dot(oc, u);
  glm::dvec3 dPerp = ray.direction - du * u, oPerp = oc - ou * u;
  double qa = glm::dot(dPerp, dPerp), qb = glm::dot(oPerp, dPerp),
         qc = glm::dot(oPerp, oPerp) - c.radius * c.radius;
  double body0 = -kInf, body1 = kInf;
  if (qa > 1e-18) {
    double h = qb * qb - qa * qc;
    if (h < 0) return std::nullopt;
    double root = std::sqrt(h);
    body0 = (-qb - root) / qa;
    body1 = (-qb + root) / qa;
  } else if (qc > 0) {
    return std::nullopt;  // parallel to the axis, outside the radius
  }
  double slab0 = -kInf, slab1 = kInf;
  if (std::abs(du) > 1e-18) {
    slab0 = (0 - ou) / du;
    slab1 = (len - ou) / du;
    if (slab0 > slab1) std::swap(slab0, slab1);
  } else if (ou < 0 || ou > len) {
    return std::nullopt;  // perpendicular to the axis, beside the caps
  }
  double t0 = std::max(body0, slab0), t1 = std::min(body1, slab1);
  if (t0 > t1 || !std::isfinite(t0) || !std::isfinite(t1)) return std::nullopt;
  auto at = [&](double t, bool onBody) {
    glm::dvec3 p = oc + ray.direction * t;
    double y = glm::dot(p, u);
    // surface.frag: body halves split at y = len/2 (step() is >=), caps by their end.
    if (onBody) return PrimitiveHit{t, (p - u * y) / c.radius, y >= 0.5 * len};
    bool atB = y > 0.5 * len;
    return PrimitiveHit{t, atB ? u : -u, atB};
  };
  return Span{at(t0, body0 >= slab0), at(t1, body1 <= slab1)};
}

}  // namespace jcf::reference
