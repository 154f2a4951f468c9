#include "jcf/reference/ray_tracer.h"

#include <algorithm>
#include <cmath>

#include "jcf/reference/pixel_camera.h"

namespace jcf::reference {
namespace {

constexpr std::uint32_t kLeafSize = 4;

struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
  void add(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
};

Box bounds(const Sphere& s) { return {s.centre - s.radius, s.centre + s.radius}; }

// A cylinder's box: the end discs' extents, r * sqrt(1 - u_i^2) on each axis.
Box bounds(const Cylinder& c) {
  glm::dvec3 u = glm::normalize(c.b - c.a);
  glm::dvec3 e = c.radius * glm::sqrt(glm::max(glm::dvec3(1.0) - u * u, glm::dvec3(0.0)));
  return {glm::min(c.a, c.b) - e, glm::max(c.a, c.b) + e};
}

// Ray vs box: the parameter interval inside it, clipped to [tMin, tMax].
bool hitsBox(const glm::dvec3& lo, const glm::dvec3& hi, const Ray& ray, double tMin, double tMax) {
  for (int i = 0; i < 3; ++i) {
    double o = ray.origin[i], d = ray.direction[i];
    if (d == 0) {
      if (o < lo[i] || o > hi[i]) return false;
      continue;
    }
    double t0 = (lo[i] - o) / d, t1 = (hi[i] - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMin > tMax) return false;
  }
  return true;
}

// The first surface after tMin: the entering one, or the leaving one from inside.
std::optional<PrimitiveHit> firstAfter(const std::optional<Span>& span, double tMin, double tMax) {
  if (!span) return std::nullopt;
  if (span->enter.t > tMin && span->enter.t < tMax) return span->enter;
  if (span->enter.t <= tMin && span->leave.t > tMin && span->leave.t < tMax) return span->leave;
  return std::nullopt;
}

}  // namespace

RayTracer::RayTracer(std::vector<Sphere> spheres, std::vector<Cylinder> cylinders)
    : spheres_(std::move(spheres)), cylinders_(std::move(cylinders)) {
  for (std::uint32_t i = 0; i < spheres_.size(); ++i) order_.push_back({PrimitiveKind::Sphere, i});
  for (std::uint32_t i = 0; i < cylinders_.size(); ++i)
    order_.push_back({PrimitiveKind::Cylinder, i});
  if (!order_.empty()) build(0, static_cast<std::uint32_t>(order_.size()));
}

RayTracer RayTracer::inViewSpace(const render::Scene& scene, const render::Mat4& view) {
  glm::dmat4 v = toDmat4(view);
  auto toView = [&](float x, float y, float z) { return glm::dvec3(v * glm::dvec4(x, y, z, 1)); };
  auto rgb = [](const std::array<std::uint8_t, 4>& c) { return Srgb{c[0], c[1], c[2]}; };
  std::vector<Sphere> spheres;
  for (const auto& a : scene.atoms)
    spheres.push_back({toView(a.x, a.y, a.z), a.radius, rgb(a.color)});
  std::vector<Cylinder> cylinders;
  for (const auto& c : scene.connectors)
    cylinders.push_back({toView(c.ax, c.ay, c.az), toView(c.bx, c.by, c.bz), c.radius,
                         rgb(c.colorA), rgb(c.colorB)});
  return RayTracer(std::move(spheres), std::move(cylinders));
}

// Median split on the longest axis of the centroids: simple, and balanced enough here.
std::uint32_t RayTracer::build(std::uint32_t first, std::uint32_t count) {
  auto box = [&](const Item& it) {
    return it.kind == PrimitiveKind::Sphere ? bounds(spheres_[it.index])
                                            : bounds(cylinders_[it.index]);
  };
  Box all, centres;
  for (std::uint32_t i = first; i < first + count; ++i) {
    Box b = box(order_[i]);
    all.add(b);
    glm::dvec3 c = 0.5 * (b.lo + b.hi);
    centres.add({c, c});
  }
  auto self = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({all.lo, all.hi, first, count, 0, 0});
  if (count <= kLeafSize) return self;
  glm::dvec3 extent = centres.hi - centres.lo;
  int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
  std::uint32_t half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](const Item& a, const Item& b) {
    Box ba = box(a), bb = box(b);
    return ba.lo[axis] + ba.hi[axis] < bb.lo[axis] + bb.hi[axis];
  });
  std::uint32_t left = build(first, half);
  std::uint32_t right = build(first + half, count - half);
  nodes_[self].count = 0;
  nodes_[self].left = left;
  nodes_[self].right = right;
  return self;
}

template <bool kAnyHit>
std::optional<Hit> RayTracer::traverse(const Ray& ray, double tMin, double tMax) const {
  std::optional<Hit> best;
  if (nodes_.empty()) return best;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!hitsBox(node.lo, node.hi, ray, tMin, tMax)) continue;
    if (node.count == 0) {
      stack[top++] = node.left;
      stack[top++] = node.right;
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const Item& it = order_[i];
      bool sphere = it.kind == PrimitiveKind::Sphere;
      std::optional<PrimitiveHit> h = firstAfter(
          sphere ? intersect(spheres_[it.index], ray) : intersect(cylinders_[it.index], ray), tMin,
          tMax);
      if (!h) continue;
      tMax = h->t;
      Hit hit;
      hit.t = h->t;
      hit.position = ray.origin + ray.direction * h->t;
      hit.normal = h->normal;
      hit.kind = it.kind;
      hit.index = it.index;
      if (sphere) {
        hit.color = spheres_[it.index].color;
      } else {
        const Cylinder& c = cylinders_[it.index];
        hit.color = h->endB ? c.colorB : c.colorA;
      }
      best = hit;
      if (kAnyHit) return best;
    }
  }
  return best;
}

std::optional<Hit> RayTracer::nearest(const Ray& ray, double tMin, double tMax) const {
  return traverse<false>(ray, tMin, tMax);
}

bool RayTracer::occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tMax,
                         double tMin) const {
  return traverse<true>(Ray{origin, direction}, tMin, tMax).has_value();
}

}  // namespace jcf::reference
