// The pure maths of the post references: the implied thin lens, the lens jitter's fixed focus
// plane, the cosine-weighted directions.
#include <gtest/gtest.h>

#include <cmath>

#include "jcf/reference/ambient_occlusion.h"
#include "jcf/reference/depth_of_field.h"
#include "jcf/render/camera.h"

namespace jcf::reference {
namespace {

TEST(ThinLens, ImpliedCircleOfConfusionFollowsTheLayers) {
  DofLayers layers{{0.1, 0.3, 0.6, 0.8}, 3, 5};
  EXPECT_DOUBLE_EQ(layers.impliedCocPixels(0.05), 6);
  EXPECT_DOUBLE_EQ(layers.impliedCocPixels(0.2), 3);
  EXPECT_DOUBLE_EQ(layers.impliedCocPixels(0.45), 0);
  EXPECT_DOUBLE_EQ(layers.impliedCocPixels(0.7), 5);
  EXPECT_DOUBLE_EQ(layers.impliedCocPixels(0.9), 10);
  DofLayers farOnly{{0, 0, 0.7, 0.9}, 4, 4};
  EXPECT_DOUBLE_EQ(farOnly.impliedCocPixels(0), 0) << "no near layer: the near blur is unused";
}

TEST(ThinLens, FocusesInsideTheFocusLayerAndBlursBothEnds) {
  DofLayers layers{{0.1, 0.3, 0.6, 0.8}, 3, 5};
  double n = 10, f = 20;
  ThinLens lens = thinLensFor(layers, n, f, std::tan(0.35), 480);
  auto z = [&](double t) { return n + t * (f - n); };
  EXPECT_GT(lens.focusDistance, z(0.3));
  EXPECT_LT(lens.focusDistance, z(0.6));
  EXPECT_GT(lens.cocPixels(z(0)), 3);
  EXPECT_GT(lens.cocPixels(z(1)), 5);
  EXPECT_NEAR(lens.aperture, lens.cocScale * 2 * std::tan(0.35) / 480, 1e-12);
}

TEST(ThinLens, FarLayerOnlyFocusesInFrontOfTheTransition) {
  DofLayers layers{{0, 0, 0.7, 0.9}, 4, 4};
  ThinLens lens = thinLensFor(layers, 10, 20, 0.4, 100);
  EXPECT_LT(lens.focusDistance, 17);
  EXPECT_GT(lens.cocPixels(20), lens.cocPixels(10)) << "the back blurs more than the front";
  EXPECT_GT(lens.cocPixels(20), 4);
}

TEST(ThinLens, NoLayerIsAPinhole) {
  EXPECT_EQ(thinLensFor({{0, 0, 1, 1}, 4, 4}, 10, 20, 0.4, 100).aperture, 0);
}

TEST(LensJitter, KeepsTheFocusPlaneAndShiftsOtherDepths) {
  render::FrameCamera c;
  c.view = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  c.projection = render::perspective(0.4f, 1.0f, 5, 30);
  render::FrameCamera j = render::jitterLens(c, false, 0.3f, -0.2f, 12);
  auto ndc = [](const render::FrameCamera& cam, std::array<float, 3> p) {
    render::Mat4 m = render::multiply(cam.projection, cam.view);
    float x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
    float y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
    float w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
    return std::array<float, 2>{x / w, y / w};
  };
  auto a = ndc(c, {1, 2, -12}), b = ndc(j, {1, 2, -12});
  EXPECT_NEAR(a[0], b[0], 1e-6);
  EXPECT_NEAR(a[1], b[1], 1e-6);
  auto far0 = ndc(c, {1, 2, -24}), far1 = ndc(j, {1, 2, -24});
  // Shift = d / tan * (1/z - 1/zf): (0.3 / 0.4) * (1/24 - 1/12) = -0.03125 in x.
  EXPECT_NEAR(far1[0] - far0[0], -0.3 / 0.4 * (1.0 / 24 - 1.0 / 12), 1e-5);
  EXPECT_EQ(render::jitterLens(c, true, 0.3f, 0.1f, 12).projection, c.projection);
}

TEST(CosineHemisphere, HasTheMomentsOfACosineLobe) {
  auto d = cosineHemisphere(512, {0.3, 0.7});
  ASSERT_GE(d.size(), 512u);
  double meanZ = 0, meanX = 0;
  for (const auto& v : d) {
    EXPECT_NEAR(glm::length(v), 1, 1e-12);
    EXPECT_GE(v.z, 0);
    meanZ += v.z;
    meanX += v.x;
  }
  // E[cos] = 2/3; the 23 x 23 strata's midpoint rule is off by 0.005 for one rotation.
  EXPECT_NEAR(meanZ / static_cast<double>(d.size()), 2.0 / 3.0, 1e-2);
  EXPECT_NEAR(meanX / static_cast<double>(d.size()), 0, 2e-3);
}

}  // namespace
}  // namespace jcf::reference
