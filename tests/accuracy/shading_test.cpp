// The GPU's toon and basic shading against the double-precision reference: away from band
// borders, connector halves and silhouettes (half a pixel), every channel is within 1/255.
#include <gtest/gtest.h>

#include <optional>

#include "gpu_frame.h"
#include "jcf/gles/headless_context.h"
#include "shading_comparison.h"
#include "with_context.h"

namespace jcf::accuracy {
namespace {

struct Case {
  const char* name;
  const char* shader;  // JSON body of the shader definition
  const char* lights;  // JSON array
  bool orthographic;
};

constexpr const char* kKeyAndFill =
    R"([{"type": "directional", "position": [-1, 1, 2], "color": [255, 240, 220]},)"
    R"( {"type": "point", "position": [2, -1, 1.5], "color": [120, 160, 255], "intensity": 0.7}])";
constexpr const char* kMovable =
    R"([{"type": "directional", "position": [1, 2, 1.5], "movable": true},)"
    R"( {"type": "point", "position": [-2, 0, 2], "color": [255, 200, 120], "movable": true}])";

const Case kCases[] = {
    {"ToonDefaults", R"("shader": "toon", "properties": {})", kKeyAndFill, false},
    {"ToonSixStepsGammaBelowOne",
     R"("shader": "toon", "properties": {"steps": 6, "scale": 0.6, "bias": 0.65, "exponent": 0.7})",
     kKeyAndFill, false},
    {"ToonThreeStepsGammaAboveOneOrtho",
     R"("shader": "toon", "properties": {"steps": 3, "scale": 0.8, "bias": 0.3, "exponent": 2.2,)"
     R"( "outline_bias": 0.3, "color": [200, 20, 20]})",
     kKeyAndFill, true},
    {"ToonMovableLightsOutline",
     R"("shader": "toon", "properties": {"steps": 5, "scale": 1.2, "bias": -0.1, "exponent": 1.5,)"
     R"( "outline_bias": 0.2})",
     kMovable, false},
    {"BasicHalfSmooth", R"("shader": "basic", "properties": {"smoothness": 0.5})", kKeyAndFill,
     false},
    {"BasicMetalOrtho",
     R"("shader": "basic", "properties": {"smoothness": 0.8, "metallic": 1.0, "color": [210, 170, 90]})",
     kKeyAndFill, true},
    {"BasicNearMirror", R"("shader": "basic", "properties": {"smoothness": 0.95, "metallic": 0.5})",
     kKeyAndFill, false},
    {"BasicRoughMovable",
     R"("shader": "basic", "properties": {"smoothness": 0.2, "metallic": 0.4})", kMovable, false},
};

class Shading : public gles::test::WithGlesContext<::testing::TestWithParam<Case>> {};

TEST_P(Shading, WithinOneLevelOfTheReference) {
  const Case& c = GetParam();
  render::Scene scene = smallScene(true);
  GpuFrame frame = renderJcf(oneShaderJcf(c.shader, c.lights, c.orthographic), scene, 96, 80);
  ASSERT_EQ(frame.error, "");
  std::string error;
  ShadingComparison r = compareShading(frame, scene, error);
  ASSERT_EQ(error, "");
  RecordProperty("max_error", r.maxError);
  RecordProperty("excluded", r.excluded);
  std::printf(
      "%s: covered %d of %d, excluded %d (%.1f %%), max error %d/255 (%d pixels off by 1),"
      " excluded max %d\n",
      c.name, r.covered, r.pixels, r.excluded, 100 * r.excludedShare(), r.maxError, r.offByOne,
      r.maxErrorExcluded);
  EXPECT_GT(r.covered, r.pixels / 5) << "the molecule must fill a good part of the image";
  EXPECT_LE(r.maxError, 1) << r.worst;
  EXPECT_LT(r.excludedShare(), 0.25);
}

INSTANTIATE_TEST_SUITE_P(Configs, Shading, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace jcf::accuracy
