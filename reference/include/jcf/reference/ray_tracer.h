#pragma once
// Double-precision ray tracing of the renderer's scene: spheres (atoms) and flat-capped
// cylinders (connectors), intersected exactly as shader_src/surface/surface.frag does, so that
// GPU images can be held against it. A BVH keeps thousands of primitives x rays fast.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <optional>
#include <vector>

#include "jcf/render/camera.h"
#include "jcf/render/scene.h"

namespace jcf::reference {

using Srgb = std::array<std::uint8_t, 3>;

struct Sphere {
  glm::dvec3 centre{0.0};
  double radius = 1;
  Srgb color{255, 255, 255};
};

// Capped with flat discs at both ends (connector.vert / surface.frag rayCylinder).
struct Cylinder {
  glm::dvec3 a{0.0}, b{0.0, 0.0, 1.0};
  double radius = 1;
  Srgb colorA{255, 255, 255}, colorB{255, 255, 255};  // half towards a, half towards b
};

enum class PrimitiveKind { Sphere, Cylinder };

struct Hit {
  double t = 0;  // along the ray: position = origin + t * direction
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0};  // unit, pointing out of the primitive
  PrimitiveKind kind = PrimitiveKind::Sphere;
  std::size_t index = 0;  // into spheres() or cylinders()
  Srgb color{};           // sRGB colour of the primitive at the hit (a connector's half)
};

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit
};

class RayTracer {
 public:
  RayTracer(std::vector<Sphere> spheres, std::vector<Cylinder> cylinders);
  // The scene's primitives in the camera's view space (what the shaders intersect in).
  static RayTracer inViewSpace(const render::Scene& scene, const render::Mat4& view);

  // Nearest surface with t in (tMin, tMax); rays starting inside a primitive hit its far side.
  std::optional<Hit> nearest(const Ray& ray, double tMin = 0,
                             double tMax = std::numeric_limits<double>::infinity()) const;
  // Whether any surface lies along the ray with t in (tMin, tMax) (shadow / AO rays).
  bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tMax,
                double tMin = 0) const;

  const std::vector<Sphere>& spheres() const { return spheres_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }

 private:
  struct Node {
    glm::dvec3 lo{0.0}, hi{0.0};
    std::uint32_t first = 0, count = 0;  // leaf: primitives [first, first+count) of order_
    std::uint32_t left = 0, right = 0;   // inner node (count == 0): children
  };
  struct Item {
    PrimitiveKind kind;
    std::uint32_t index;
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);
  template <bool kAnyHit>
  std::optional<Hit> traverse(const Ray& ray, double tMin, double tMax) const;

  std::vector<Sphere> spheres_;
  std::vector<Cylinder> cylinders_;
  std::vector<Item> order_;
  std::vector<Node> nodes_;
};

// Where the line of a ray meets one convex primitive: the surface it enters through and the
// one it leaves through (the inverted hull draws the latter). Nullopt when it misses.
struct PrimitiveHit {
  double t = 0;
  glm::dvec3 normal{0.0};  // unit, outwards
  bool endB = false;       // cylinders: on the half towards b (surface.frag's hit.endB)
};
struct Span {
  PrimitiveHit enter, leave;
};
std::optional<Span> intersect(const Sphere& s, const Ray& ray);
std::optional<Span> intersect(const Cylinder& c, const Ray& ray);

}  // namespace jcf::reference
