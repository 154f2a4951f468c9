// Pins the counts of the cost model on small hand-written shaders (rules: docs/budget.md).
#include <gtest/gtest.h>

#include "budget_test_util.h"
#include "jcf/spirv/inspect.hpp"

namespace jcf::budget {
namespace {

using testing::costOf;
using testing::fragmentCost;

TEST(BudgetCost, CountsExactlyTwoTextureSamples) {
  const StageCost c = fragmentCost(R"(
uniform sampler2D a;
uniform sampler2D b;
in vec2 uv;
out vec4 o;
void main() { o = texture(a, uv) + texture(b, uv * 2.0); })");
  EXPECT_EQ(c.textureSamples, 2u);
  EXPECT_EQ(c.total.texture, 2.0);
  EXPECT_EQ(c.resources.samplers, 2u);
  EXPECT_EQ(c.resources.drawBuffers, 1u);
  EXPECT_EQ(c.branches, 0u);
  ASSERT_TRUE(c.longestPath.has_value());
  EXPECT_EQ(c.longestPath->texture, 2.0);
  EXPECT_EQ(c.shortestPath.texture, 2.0);
}

TEST(BudgetCost, PowIsLog2ThenExp2AsValhallLowersThem) {
  const StageCost c = fragmentCost(R"(
uniform float x;
uniform float y;
out vec4 o;
void main() { o = vec4(pow(x, y)); })");
  // log2: FREXPE, S32_TO_F32, FADD_LSCALE, FLOGD, FMA; exp2: FMA_RSCALE, F32_TO_S32, FEXP.
  EXPECT_EQ(c.total.sfu, 2.0);
  EXPECT_EQ(c.total.fma, 3.0);
  EXPECT_EQ(c.total.cvt, 3.0);
  EXPECT_EQ(c.total.loadStore, 0.0);  // uniforms are preloaded (Mali's push space)
  EXPECT_EQ(c.uniformLoads, 2u);
  EXPECT_EQ(c.resources.uniformVectors, 2u);
}

TEST(BudgetCost, NormalizeVec3IsDotRsqAndMultiply) {
  const StageCost c = fragmentCost(R"(
uniform vec3 v;
out vec4 o;
void main() { o = vec4(normalize(v), 1.0); })");
  EXPECT_EQ(c.total.sfu, 1.0);
  EXPECT_EQ(c.total.fma, 6.0);  // dot: 3, multiply: 3
}

TEST(BudgetCost, OnlyTheRowsReadOfAMatrixProductCost) {
  const StageCost c = fragmentCost(R"(
uniform mat4 m;
in vec4 p;
out vec4 o;
void main() { vec4 q = m * p; o = vec4(q.z / q.w); })");
  EXPECT_EQ(c.total.fma, 9.0);  // rows z and w: 2 x 4, and the divide's multiply
  EXPECT_EQ(c.total.sfu, 1.0);  // the divide's reciprocal
}

TEST(BudgetCost, Vec3AddCountsThreeOps) {
  const StageCost c = fragmentCost(R"(
uniform vec3 a;
uniform vec3 b;
out vec4 o;
void main() { o = vec4(a + b, 1.0); })");
  EXPECT_EQ(c.total.fma, 3.0);
}

TEST(BudgetCost, BranchOnUniformGivesShorterShortestPath) {
  const StageCost c = fragmentCost(R"(
uniform float u;
uniform sampler2D t;
in vec2 uv;
out vec4 o;
void main() {
  vec4 c = vec4(0.0);
  if (u > 0.5) c = texture(t, uv) * u;
  o = c;
})");
  EXPECT_EQ(c.branches, 1u);
  EXPECT_EQ(c.loops, 0u);
  ASSERT_TRUE(c.longestPath.has_value());
  EXPECT_EQ(c.shortestPath.texture, 0.0);
  EXPECT_EQ(c.longestPath->texture, 1.0);
  EXPECT_LT(c.shortestPath.fma, c.longestPath->fma);
}

TEST(BudgetCost, LoopWithUniformBoundIsUnbounded) {
  const StageCost c = fragmentCost(R"(
uniform int n;
uniform sampler2D t;
in vec2 uv;
out vec4 o;
void main() {
  float acc = 0.0;
  for (int i = 0; i < n; ++i) acc += texture(t, uv * float(i)).x;
  o = vec4(acc);
})");
  EXPECT_EQ(c.loops, 1u);
  EXPECT_EQ(c.unboundedLoops, 1u);
  EXPECT_FALSE(c.longestPath.has_value());
  EXPECT_EQ(c.shortestPath.texture, 0.0);  // n may be 0: the shortest path skips the body
}

TEST(BudgetCost, UnrolledConstantLoopHasNoLoopAndIsBounded) {
  const StageCost c = fragmentCost(R"(
#extension GL_EXT_control_flow_attributes : require
layout(constant_id = 0) const int N = 4;
uniform sampler2D t;
in vec2 uv;
out vec4 o;
void main() {
  float acc = 0.0;
  [[unroll]] for (int i = 0; i < N; ++i) acc += texture(t, uv * float(i + 1)).x;
  o = vec4(acc);
})");
  EXPECT_EQ(c.loops, 0u);
  EXPECT_EQ(c.branches, 0u);
  ASSERT_TRUE(c.longestPath.has_value());
  EXPECT_EQ(c.longestPath->texture, 4.0);
  EXPECT_EQ(c.textureSamples, 4u);
}

TEST(BudgetCost, ConstantLoopKeptAsLoopMultipliesByTripCount) {
  const StageCost c = fragmentCost(R"(
uniform sampler2D t;
in vec2 uv;
out vec4 o;
void main() {
  float acc = 0.0;
  for (int i = 0; i < 5; ++i) acc += texture(t, uv * float(i + 1)).x;
  o = vec4(acc);
})");
  EXPECT_EQ(c.loops, 1u);
  EXPECT_EQ(c.unboundedLoops, 0u);
  ASSERT_TRUE(c.longestPath.has_value());
  EXPECT_EQ(c.longestPath->texture, 5.0);
  EXPECT_EQ(c.textureSamples, 1u);  // static count
}

TEST(BudgetCost, Mat4AndVec3UniformsAreFiveVectors) {
  const StageCost c = costOf(spirv::Stage::Vertex, R"(#version 310 es
uniform mat4 m;
uniform vec3 offset;
in vec4 p;
void main() { gl_Position = m * p + vec4(offset, 0.0); })");
  EXPECT_EQ(c.resources.uniformVectors, 5u);
  EXPECT_GE(c.total.fma, 16.0);  // mat4 * vec4 = 16
  EXPECT_TRUE(c.precisionWarnings.empty());
}

TEST(BudgetCost, ThreeVec4VaryingsAreThreeVectors) {
  const StageCost c = fragmentCost(R"(
in vec4 a;
in vec4 b;
in vec4 c;
out vec4 o;
void main() { o = a * b + c; })");
  EXPECT_EQ(c.resources.varyingVectors, 3u);
  EXPECT_EQ(c.varyingLoads, 3u);
  EXPECT_EQ(c.varyingComponents, 12u);
  EXPECT_EQ(c.total.loadStore, 0.0);
  EXPECT_EQ(c.total.varying, 24.0);  // 12 fp32 channels, two 16-bit units each
  EXPECT_EQ(c.total.fma, 4.0);       // a * b + c fuses
}

TEST(BudgetCost, MediumpVaryingsInterpolateAtHalfTheCost) {
  const StageCost c = fragmentCost(R"(
in mediump vec4 a;
out mediump vec4 o;
void main() { o = a; })");
  EXPECT_EQ(c.total.varying, 4.0);
}

TEST(BudgetCost, WorkOnConstantsAndUnreadValuesIsFree) {
  const StageCost c = fragmentCost(R"(
uniform vec3 n;
out vec4 o;
void main() {
  vec3 l = normalize(vec3(1.0, 2.0, 3.0));  // folded
  vec3 unused = n * 3.0;
  o = vec4(dot(n, l));
})");
  EXPECT_EQ(c.total.sfu, 0.0);
  EXPECT_EQ(c.total.fma, 3.0);  // the dot
}

TEST(BudgetCost, MediumpShareZeroForHighpAndPositiveForMediump) {
  const std::string body = R"(
uniform vec4 a;
uniform vec4 b;
out vec4 o;
void main() { o = a * b + a; })";
  const StageCost high =
      costOf(spirv::Stage::Fragment, "#version 310 es\nprecision highp float;\n" + body);
  const StageCost med =
      costOf(spirv::Stage::Fragment, "#version 310 es\nprecision mediump float;\n" + body);
  EXPECT_GT(high.arithmeticOps, 0.0);
  EXPECT_EQ(high.mediumpShare(), 0.0);
  EXPECT_GT(med.mediumpShare(), 0.0);
}

TEST(BudgetCost, FragDepthFromMediumpValueWarns) {
  const char* kShader = R"(#version 310 es
precision highp float;
uniform %s float z;
out vec4 o;
void main() {
  %s float d = z * 0.5 + 0.25;
  gl_FragDepth = d;
  o = vec4(1.0);
})";
  auto make = [&](const char* p) {
    char buf[512];
    std::snprintf(buf, sizeof buf, kShader, p, p);
    return costOf(spirv::Stage::Fragment, buf);
  };
  const StageCost med = make("mediump");
  const StageCost high = make("highp");
  ASSERT_EQ(med.precisionWarnings.size(), 1u);
  EXPECT_NE(med.precisionWarnings[0].find("gl_FragDepth"), std::string::npos);
  EXPECT_TRUE(high.precisionWarnings.empty());
}

TEST(BudgetCost, SizesAndBadInput) {
  const StageCost c = fragmentCost("out vec4 o;\nvoid main() { o = vec4(1.0); }");
  EXPECT_GT(c.spirvBytes, 20u);
  EXPECT_GT(c.esslBytes, 0u);
  const StageCost bad = analyzeStage({1, 2, 3}, spirv::Stage::Fragment, "");
  EXPECT_NE(bad.error, "");
}

}  // namespace
}  // namespace jcf::budget
