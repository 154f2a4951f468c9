// Depth and position arithmetic is never mediump in the emitted ESSL (fp16 has 11 bits: a
// view-space z of 100 is off by 0.06, window depth by 5e-4). Checked on the text that ships,
// for every variant of every config in configs/ and of a parameter sweep. The budget model
// (compiler/budget) warns about the same on SPIR-V; this is the check on the final code.
#include <gtest/gtest.h>

#include <filesystem>

#include "compile_test_support.h"
#include "essl_dataflow.h"

namespace jcf::stability {
namespace {

void expectHighpPositions(const bundle::Bundle& b, const std::string& what) {
  ASSERT_FALSE(b.programs.empty()) << what;
  for (const auto& p : b.programs)
    for (const std::string* s : {&p.vertexSource, &p.fragmentSource})
      for (const auto& problem : mediumpPositionValues(*s))
        ADD_FAILURE() << what << " " << p.name
                      << (s == &p.vertexSource ? " vertex: " : " fragment: ") << problem;
}

TEST(EsslPrecision, TheCheckFindsMediumpPositions) {
  const std::string depth = R"(#version 300 es
precision highp float;
in vec3 vViewPos;
uniform mat4 uProj;
void main()
{
    mediump vec3 p = vViewPos * 2.0;
    vec4 clip = uProj * vec4(p, 1.0);
    gl_FragDepth = clip.z / clip.w;
}
)";
  EXPECT_EQ(mediumpPositionValues(depth).size(), 1u);
  const std::string reconstruction = R"(#version 300 es
precision highp float;
uniform highp sampler2D uDepth;
uniform vec2 uNearFar;
in vec2 vUv;
layout(location = 0) out mediump vec4 oColor;
void main()
{
    mediump float t = texture(uDepth, vUv).x * uNearFar.y;
    float w = t < 0.5 ? 1.0 : 0.0;
    oColor = vec4(w);
}
)";
  EXPECT_EQ(mediumpPositionValues(reconstruction).size(), 1u);
  std::string lowpSampler = reconstruction;
  lowpSampler.replace(lowpSampler.find("highp sampler2D"), 5, "lowp");
  EXPECT_EQ(mediumpPositionValues(lowpSampler).size(), 2u);
  // Colour computed in mediump from a depth weight is fine: it reaches no coordinate.
  const std::string colour = R"(#version 300 es
precision highp float;
uniform highp sampler2D uDepth;
uniform highp sampler2D uColor;
in vec2 vUv;
layout(location = 0) out mediump vec4 oColor;
void main()
{
    float w = texture(uDepth, vUv).x > 0.5 ? 1.0 : 0.0;
    mediump vec3 c = texture(uColor, vUv).xyz * w;
    oColor = vec4(c, 1.0);
}
)";
  EXPECT_EQ(mediumpPositionValues(colour).size(), 0u);
}

TEST(EsslPrecision, EveryConfigInConfigsKeepsPositionsHighp) {
  int configs = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(JCF_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".json") continue;
    ++configs;
    std::string name = entry.path().stem().string();
    expectHighpPositions(testing::compilePaperConfig(name).bundle, name);
  }
  EXPECT_GE(configs, 4);
}

TEST(EsslPrecision, AParameterSweepKeepsPositionsHighp) {
  // Both projections x two surface pairs, each bundle with every post-effect shape chained:
  // DoF with and without near/far layers, SSAO at full and half resolution; shadows and a
  // movable light.
  const std::string effects = R"(
      {"name": "d0", "shader": "dofPost", "properties": {"layers": [0, 0, 0.7, 0.9]}},
      {"name": "d1", "shader": "dofPost", "properties": {"layers": [0.1, 0.2, 1, 1]}},
      {"name": "d2", "shader": "dofPost", "properties": {"layers": [0.1, 0.3, 0.6, 0.8]}},
      {"name": "a0", "shader": "ssaoPost", "properties": {"resolution": "full", "blur": 0}},
      {"name": "a1", "shader": "ssaoPost", "properties": {"resolution": "half"}}],
    "lights": [{"type": "directional", "position": [1, 1, 1], "shadow": "soft"},
               {"type": "point", "position": [2, 0, 2], "shadow": "hard", "movable": true}]})";
  const char* pairs[][2] = {
      {R"("shader": "basic", "properties": {"smoothness": 1, "metallic": 1})",
       R"("shader": "toon", "properties": {"exponent": 3, "outline_bias": 0.3, "hull_size": 0.2})"},
      {R"("shader": "toon", "properties": {"exponent": 1})", R"("shader": "basic")"}};
  for (bool ortho : {false, true})
    for (const auto& pair : pairs) {
      std::string jcf = std::string(R"({"camera": {"orthographic": )") +
                        (ortho ? "true" : "false") +
                        R"(}, "mapping": {"atom": "s", "connector": "c",
                        "post_effects": ["d0", "a0", "d1", "a1", "d2"]},
          "shaders": [{"name": "s", )" +
                        pair[0] + R"(}, {"name": "c", )" + pair[1] + "}," + effects;
      expectHighpPositions(testing::compileText(jcf).bundle,
                           std::string(pair[0]) + (ortho ? " ortho" : " persp"));
    }
}

}  // namespace
}  // namespace jcf::stability
