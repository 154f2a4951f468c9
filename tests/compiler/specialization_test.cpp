// Golden assertions on the emitted GLSL ES 3.00: every decision a JCF fixes costs nothing at
// run time (no pow at exponent 1, no outline code at threshold 0, no loops, constants folded).
#include <gtest/gtest.h>

#include "compile_test_support.h"
#include "jcf/bundle/codec.h"

namespace jcf::testing {
namespace {

std::string toonShader(const std::string& properties) {
  return R"("shader": "toon", "properties": {)" + properties + "}";
}

const std::string& atomFragment(const pipeline::CompileOutput& out) {
  static const std::string none;
  const bundle::Program* p = findProgram(out.bundle, "atom.s");
  EXPECT_NE(p, nullptr);
  return p ? p->fragmentSource : none;
}

TEST(Specialization, ExponentOneHasNoPow) {
  auto one = compileText(singleShaderConfig(toonShader(R"("exponent": 1)")));
  EXPECT_EQ(countOf(atomFragment(one), "pow("), 0u);
  auto two = compileText(singleShaderConfig(toonShader(R"("exponent": 2)")));
  EXPECT_EQ(countOf(atomFragment(two), "pow("), 1u);  // one light: one band evaluation
}

TEST(Specialization, StepsAreFoldedIntoConstants) {
  auto out =
      compileText(singleShaderConfig(toonShader(R"("steps": 4, "scale": 0.5, "bias": 0.5)")));
  const std::string& fs = atomFragment(out);
  // s / (a+b)^g = 4 and (a+b)^g / s = 0.25 appear as literals around the floor.
  EXPECT_NE(fs.find("0.25 * floor(4.0 *"), std::string::npos) << fs;
  for (const auto& u : findProgram(out.bundle, "atom.s")->uniforms)
    EXPECT_EQ(u.name.find("Toon"), std::string::npos) << u.name;
}

TEST(Specialization, OutlineThresholdZeroHasNoOutlineCode) {
  auto off =
      compileText(singleShaderConfig(toonShader(R"("outline_bias": 0, "color": [255, 0, 0])")));
  auto on =
      compileText(singleShaderConfig(toonShader(R"("outline_bias": 0.3, "color": [255, 0, 0])")));
  // The threshold and the outline colour (linear red = 1, 0, 0) appear only with the outline.
  EXPECT_EQ(countOf(atomFragment(off), "0.300000011920928955078125"), 0u);
  EXPECT_EQ(countOf(atomFragment(on), "0.300000011920928955078125"), 1u);
  EXPECT_EQ(countOf(atomFragment(off), "vec3(1.0, 0.0, 0.0)"), 0u);
  EXPECT_GT(countOf(atomFragment(on), "vec3(1.0, 0.0, 0.0)"), 0u);
}

TEST(Specialization, NoLoopsNoSpecConstantsLeftInAnyVariant) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    auto out = compilePaperConfig(name);
    for (const auto& p : out.bundle.programs)
      for (const std::string* s : {&p.vertexSource, &p.fragmentSource}) {
        EXPECT_EQ(countOf(*s, "for ("), 0u) << name << " " << p.name;
        EXPECT_EQ(countOf(*s, "while"), 0u) << name << " " << p.name;
        EXPECT_EQ(countOf(*s, "SPIRV_CROSS_CONSTANT_ID"), 0u) << name << " " << p.name;
        EXPECT_EQ(countOf(*s, "#version 300 es"), 1u) << name << " " << p.name;
      }
  }
}

TEST(Specialization, SsaoLoopIsUnrolledToExactlyNSamples) {
  for (int samples : {4, 16, 32}) {
    auto out = compileText(
        singleShaderConfig(R"("shader": "basic")",
                           R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"samples": )" +
                               std::to_string(samples) + "}}",
                           R"(["ao"])"));
    const bundle::Program* p = findProgram(out.bundle, "ao.occlusion");
    ASSERT_NE(p, nullptr);
    // N kernel samples + the centre pixel's own depth.
    EXPECT_EQ(countOf(p->fragmentSource, "texture(uDepth"), static_cast<std::size_t>(samples) + 1);
  }
}

TEST(Specialization, OrthographicRaysNeedNoNormalize) {
  auto ortho = compileText(singleShaderConfig(R"("shader": "basic")", "", "[]", true));
  auto persp = compileText(singleShaderConfig(R"("shader": "basic")", "", "[]", false));
  EXPECT_EQ(countOf(atomFragment(ortho), "normalize(vViewPos)"), 0u);
  EXPECT_EQ(countOf(atomFragment(persp), "normalize(vViewPos)"), 1u);
}

// Depth and position precision of every variant: tests/stability/essl_precision_test.cpp
// (a data-flow check on the emitted text, for configs/ and a parameter sweep).

TEST(Specialization, BundlesAreByteIdenticalRunAfterRun) {
  for (const char* name : {"advertisement", "future"}) {
    auto a = bundle::writeBundle(compilePaperConfig(name).bundle);
    auto b = bundle::writeBundle(compilePaperConfig(name).bundle);
    EXPECT_EQ(a, b) << name;
  }
}

}  // namespace
}  // namespace jcf::testing
