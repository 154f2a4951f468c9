// Shadow maps against ray-traced shadows (docs/accuracy.md "Shadows"): a lone sphere's lit side
// is untouched by its own shadow map (no acne), and hard and soft shadows over a small scene
// come within a stated RMSE of shadow rays to a point / directional light and over the area
// light the soft filter stands for.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gpu_frame.h"
#include "plan/soft_shadow.h"
#include "shadow_comparison.h"
#include "with_context.h"

namespace jcf::accuracy {
namespace {

constexpr const char* kToon = R"("shader": "toon", "properties": {"steps": 4})";
constexpr const char* kBasic = R"("shader": "basic", "properties": {"smoothness": 0.5})";

// `extra`: more keys of the light, e.g. R"(, "shadow_map": 512)".
std::string light(const char* type, const char* position, const char* shadow,
                  const char* extra = "") {
  return std::string(R"([{"type": ")") + type + R"(", "position": )" + position +
         R"(, "shadow": ")" + shadow + "\"" + extra + "}]";
}

render::Scene loneSphere() {
  render::Scene s;
  s.atoms.push_back({0.0f, 0.0f, 0.0f, 1.5f, {200, 200, 200, 255}});
  s.radius = 1.5f;
  return s;
}

struct AcneCase {
  const char* name;
  const char* shader;
  const char* type;
  const char* position;
  const char* shadow;
};

const AcneCase kAcneCases[] = {
    {"ToonDirectionalHard", kToon, "directional", "[-1, 1, 2]", "hard"},
    {"ToonDirectionalSoft", kToon, "directional", "[-1, 1, 2]", "soft"},
    {"ToonPointHard", kToon, "point", "[2, 1, 1.5]", "hard"},
    {"BasicPointSoft", kBasic, "point", "[2, 1, 1.5]", "soft"},
    {"ToonGrazingHard", kToon, "directional", "[1, 0, 0.3]", "hard"},
};

class NoAcne : public gles::test::WithGlesContext<::testing::TestWithParam<AcneCase>> {};

// The lit side of one sphere: its shadow map may not darken any pixel of it. The lit side is
// n.l > 0 for a hard shadow; a soft one stands for a light disc, part of which sets behind the
// tangent plane for n.l below the sine of its angular radius (the self-shadow penumbra, also in
// the reference), so its lit side starts there.
TEST_P(NoAcne, LitSideMatchesTheUnshadowedRender) {
  const AcneCase& c = GetParam();
  render::Scene scene = loneSphere();
  GpuFrame lit =
      renderJcf(oneShaderJcf(c.shader, light(c.type, c.position, "none"), false), scene, 128, 128);
  GpuFrame shadowed = renderJcf(oneShaderJcf(c.shader, light(c.type, c.position, c.shadow), false),
                                scene, 128, 128);
  ASSERT_EQ(lit.error, "");
  ASSERT_EQ(shadowed.error, "");
  const double litFrom =
      std::string(c.shadow) == "soft" ? std::sin(plan::kSoftLightAngularRadius) : 0.0;
  LitDifference d = litDifference(shadowed, lit, scene, 0, litFrom);
  std::printf("%s: %d lit pixels, %d differ, max %d/255\n", c.name, d.pixels, d.differing,
              d.maxError);
  EXPECT_GT(d.pixels, 3000);
  // Acne darkens by many levels in bands. What is allowed: the two programs' mediump light sums
  // an ulp apart, which the highp sRGB encode shows as one level where a value lies on a
  // rounding border (measured: 71 of 5,927 pixels for the soft GGX case, none elsewhere).
  EXPECT_LE(d.maxError, 1);
  EXPECT_LT(d.differing, d.pixels / 50);
}

INSTANTIATE_TEST_SUITE_P(Lights, NoAcne, ::testing::ValuesIn(kAcneCases),
                         [](const auto& p) { return std::string(p.param.name); });

struct RmseCase {
  const char* name;
  const char* shader;
  const char* type;
  const char* position;
  const char* shadow;
  double bound;  // RMSE in 1/255 steps: the measured value with margin (docs/accuracy.md)
  bool closerThanNoShadow;  // whether the map must beat leaving the shadow out altogether
  const char* extra = "";   // shadow_map / shadow_taps when not the defaults
};

const RmseCase kRmseCases[] = {
    // The defaults: a 2048 map for a hard shadow, 1024 and 4 taps for a soft one.
    {"DirectionalHard", kBasic, "directional", "[1, 1.5, 2]", "hard", 0.95, true},
    {"DirectionalSoft", kBasic, "directional", "[1, 1.5, 2]", "soft", 0.9, true},
    // Toon lights the back (n.l < 0): the self-shadow there is the primitive's own, exact
    // (convexity), not the map's, whose bias lets a band behind the terminator through.
    {"PointHard", kToon, "point", "[2, 1, 2]", "hard", 0.7, true},
    {"PointSoft", kToon, "point", "[2, 1, 2]", "soft", 1.0, true},
    // Other sizes and taps (the old 1024 / 6-tap defaults among them).
    {"DirectionalHardMap512", kBasic, "directional", "[1, 1.5, 2]", "hard", 1.15, true,
     R"(, "shadow_map": 512)"},
    {"DirectionalHardMap1024", kBasic, "directional", "[1, 1.5, 2]", "hard", 0.8, true,
     R"(, "shadow_map": 1024)"},
    {"PointHardMap1024", kToon, "point", "[2, 1, 2]", "hard", 0.9, true, R"(, "shadow_map": 1024)"},
    {"DirectionalSoftTaps6", kBasic, "directional", "[1, 1.5, 2]", "soft", 0.7, true,
     R"(, "shadow_taps": 6)"},
    {"PointSoftTaps6", kToon, "point", "[2, 1, 2]", "soft", 1.1, true, R"(, "shadow_taps": 6)"},
    {"PointSoftMap2048Taps12", kToon, "point", "[2, 1, 2]", "soft", 1.1, true,
     R"(, "shadow_map": 2048, "shadow_taps": 12)"},
    {"DirectionalSoftMap256Taps2", kBasic, "directional", "[1, 1.5, 2]", "soft", 1.35, true,
     R"(, "shadow_map": 256, "shadow_taps": 2)"},
};

class ShadowRmse : public gles::test::WithGlesContext<::testing::TestWithParam<RmseCase>> {};

TEST_P(ShadowRmse, WithinTheBoundOfRayTracedShadows) {
  const RmseCase& c = GetParam();
  render::Scene scene = smallScene(true);
  GpuFrame frame = renderJcf(
      oneShaderJcf(c.shader, light(c.type, c.position, c.shadow, c.extra), false), scene, 192, 160);
  ASSERT_EQ(frame.error, "");
  std::string error;
  ShadowComparison r = compareShadows(frame, scene, error);
  ASSERT_EQ(error, "");
  RecordProperty("rmse", std::to_string(r.rmse));
  std::printf("%s: rmse %.3f/255 (against no shadows %.3f/255), max %d/255\n", c.name, r.rmse,
              r.rmseUnshadowed, r.maxError);
  EXPECT_LT(r.rmse, c.bound);
  if (c.closerThanNoShadow) {
    EXPECT_LT(r.rmse, r.rmseUnshadowed) << "the shadows must be there";
  }
}

INSTANTIATE_TEST_SUITE_P(Lights, ShadowRmse, ::testing::ValuesIn(kRmseCases),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace jcf::accuracy
