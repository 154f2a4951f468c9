// The reference core itself: the BVH returns what brute force over every primitive returns,
// cylinders have flat caps and halves as surface.frag draws them, and pixel rays go back
// through the pixel they were made for.
#include "jcf/reference/ray_tracer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "jcf/reference/pixel_camera.h"

namespace jcf::reference {
namespace {

// A fixed-seed integer generator: the same scene with every standard library.
double uniform(std::mt19937& g, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(g() >> 8) / static_cast<double>(1u << 24);
}

TEST(RayTracer, BvhAgreesWithBruteForce) {
  std::mt19937 g(7);
  std::vector<Sphere> spheres;
  std::vector<Cylinder> cylinders;
  for (int i = 0; i < 1200; ++i) {
    glm::dvec3 c{uniform(g, -20, 20), uniform(g, -20, 20), uniform(g, -20, 20)};
    spheres.push_back({c, uniform(g, 0.2, 1.0), {}});
    glm::dvec3 d{uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1)};
    cylinders.push_back({c, c + 2.0 * d, uniform(g, 0.05, 0.3), {1, 1, 1}, {2, 2, 2}});
  }
  RayTracer tracer(spheres, cylinders);
  int hits = 0;
  for (int r = 0; r < 3000; ++r) {
    Ray ray{{uniform(g, -25, 25), uniform(g, -25, 25), 40},
            glm::normalize(glm::dvec3{uniform(g, -0.5, 0.5), uniform(g, -0.5, 0.5), -1})};
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : spheres)
      if (auto h = intersect(s, ray); h && h->enter.t > 0) best = std::min(best, h->enter.t);
    for (const auto& c : cylinders)
      if (auto h = intersect(c, ray); h && h->enter.t > 0) best = std::min(best, h->enter.t);
    auto hit = tracer.nearest(ray);
    ASSERT_EQ(hit.has_value(), std::isfinite(best)) << "ray " << r;
    if (!hit) continue;
    ++hits;
    EXPECT_DOUBLE_EQ(hit->t, best);
    EXPECT_TRUE(tracer.occluded(ray.origin, ray.direction, best * 1.001));
    EXPECT_FALSE(tracer.occluded(ray.origin, ray.direction, best * 0.999));
  }
  EXPECT_GT(hits, 500) << "the rays must actually meet the scene";
}

TEST(RayTracer, CylinderHasFlatCapsAndColouredHalves) {
  Cylinder c{{0, 0, 0}, {0, 0, 2}, 0.5, {10, 10, 10}, {20, 20, 20}};
  RayTracer tracer({}, {c});
  // Straight down the axis onto the cap at b: flat, normal +z, colour of b.
  auto cap = tracer.nearest({{0.2, 0, 10}, {0, 0, -1}});
  ASSERT_TRUE(cap);
  EXPECT_DOUBLE_EQ(cap->t, 8.0);
  EXPECT_EQ(cap->normal, glm::dvec3(0, 0, 1));
  EXPECT_EQ(cap->color, (Srgb{20, 20, 20}));
  // Across the body below and above the middle.
  auto lowHalf = tracer.nearest({{0, 10, 0.9}, {0, -1, 0}});
  ASSERT_TRUE(lowHalf);
  EXPECT_DOUBLE_EQ(lowHalf->t, 9.5);
  EXPECT_NEAR(lowHalf->normal.y, 1.0, 1e-15);
  EXPECT_EQ(lowHalf->color, (Srgb{10, 10, 10}));
  EXPECT_EQ(tracer.nearest({{0, 10, 1.1}, {0, -1, 0}})->color, (Srgb{20, 20, 20}));
  // Beside a cap: a rounded cap would be hit, a flat one is not.
  EXPECT_FALSE(tracer.nearest({{0, 10, 2.2}, {0, -1, 0}}));
  // From inside, the leaving surface.
  auto inside = tracer.nearest({{0, 0, 1}, {1, 0, 0}});
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(inside->t, 0.5);
}

TEST(PixelCamera, RaysGoBackThroughTheirPixel) {
  render::Scene scene;
  scene.atoms.push_back({1, 2, 3, 1, {255, 0, 0, 255}});
  scene.centerX = 1;
  scene.radius = 4;
  for (bool ortho : {false, true}) {
    bundle::CameraData data;
    data.orthographic = ortho;
    data.direction = {0.3f, -0.2f, -1};
    PixelCamera camera = PixelCamera::frame(data, scene, 96, 64);
    for (double x : {0.5, 13.25, 95.5})
      for (double y : {0.5, 40.75, 63.5}) {
        Ray ray = camera.ray(x, y);
        glm::dvec3 p = camera.project(ray.origin + 7.0 * ray.direction);
        EXPECT_NEAR(p.x, x, 1e-9) << ortho;
        EXPECT_NEAR(p.y, y, 1e-9) << ortho;
      }
    // The image centre looks at the bounding-sphere centre.
    Ray centre = camera.ray(48, 32);
    glm::dvec3 toFrame = camera.frameCentre() - centre.origin;
    EXPECT_NEAR(glm::length(glm::cross(toFrame, centre.direction)), 0.0, 1e-5) << ortho;
  }
}

}  // namespace
}  // namespace jcf::reference
