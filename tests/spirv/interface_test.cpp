#include "jcf/spirv/interface.hpp"

#include <gtest/gtest.h>

#include "jcf/spirv/reflect.hpp"
#include "jcf/spirv/specialize.hpp"
#include "test_util.hpp"

namespace jcf::spirv {
namespace {

using test::contains;

constexpr const char* kVertex = R"(#version 310 es
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
uniform mat4 uMvp;
uniform mat3 uNormalMatrix;
layout(location = 0) out vec3 vNormal;
layout(location = 1) out mediump vec4 vColor;
void main() {
  vNormal = normalize(uNormalMatrix * aNormal);
  vColor = aColor;
  gl_PointSize = 4.0;
  gl_Position = uMvp * vec4(aPos, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 310 es
precision highp float;
layout(constant_id = 0) const bool LIGHTING = true;
uniform vec3 uLightDir;
layout(location = 0) in vec3 vNormal;
layout(location = 1) in mediump vec4 vColor;
layout(location = 0) out vec4 fragColor;
void main() {
  vec4 c = vColor;
  if (LIGHTING) c.rgb *= max(dot(normalize(vNormal), uLightDir), 0.0);
  fragColor = c;
}
)";

struct Pair {
  Words vs, fs;
};

Pair specializedPair(bool lighting) {
  Pair p;
  SpirvResult fs =
      specialize(test::compileOk(Stage::Fragment, kFragment), {{0u, SpecValue{lighting}}});
  EXPECT_TRUE(fs.ok()) << formatDiagnostics(fs.diagnostics);
  SpirvResult vs = specialize(test::compileOk(Stage::Vertex, kVertex), {});
  EXPECT_TRUE(vs.ok()) << formatDiagnostics(vs.diagnostics);
  p.vs = vs.value;
  p.fs = fs.value;
  return p;
}

TEST(Interface, UnreadVaryingAndItsWorkAreRemoved) {
  const Pair p = specializedPair(false);
  const std::string fsEssl = test::emitChecked(p.fs, Stage::Fragment);
  ASSERT_FALSE(contains(fsEssl, "vNormal")) << fsEssl;  // fragment no longer reads it
  // Before pruning the vertex stage still computes the normal.
  ASSERT_TRUE(contains(test::emitChecked(p.vs, Stage::Vertex), "normalize("));

  SpirvResult pruned = removeUnusedVertexOutputs(p.vs, p.fs);
  ASSERT_TRUE(pruned.ok()) << formatDiagnostics(pruned.diagnostics);
  const std::string vsEssl = test::emitChecked(pruned.value, Stage::Vertex);
  EXPECT_FALSE(contains(vsEssl, "vNormal")) << vsEssl;
  EXPECT_FALSE(contains(vsEssl, "normalize(")) << vsEssl;
  EXPECT_FALSE(contains(vsEssl, "uNormalMatrix")) << vsEssl;
  EXPECT_FALSE(contains(vsEssl, "aNormal")) << vsEssl;  // attribute no longer used
  EXPECT_TRUE(contains(vsEssl, "vColor = aColor;")) << vsEssl;
  EXPECT_TRUE(contains(vsEssl, "gl_Position")) << vsEssl;
  EXPECT_TRUE(contains(vsEssl, "gl_PointSize = 4.0;")) << vsEssl;  // built-ins stay
  EXPECT_FALSE(hasErrors(checkStageInterfaces(pruned.value, p.fs)));
  // No warning either: every remaining output is read.
  EXPECT_TRUE(checkStageInterfaces(pruned.value, p.fs).empty())
      << formatDiagnostics(checkStageInterfaces(pruned.value, p.fs));
}

TEST(Interface, ReadVaryingsAreKept) {
  const Pair p = specializedPair(true);
  SpirvResult pruned = removeUnusedVertexOutputs(p.vs, p.fs);
  ASSERT_TRUE(pruned.ok()) << formatDiagnostics(pruned.diagnostics);
  const std::string vsEssl = test::emitChecked(pruned.value, Stage::Vertex);
  EXPECT_TRUE(contains(vsEssl, "vNormal = normalize(")) << vsEssl;
  EXPECT_TRUE(contains(vsEssl, "vColor")) << vsEssl;
}

TEST(Interface, UnprunedPairWarnsAboutDeadOutput) {
  const Pair p = specializedPair(false);
  const auto ds = checkStageInterfaces(p.vs, p.fs);
  EXPECT_FALSE(hasErrors(ds)) << formatDiagnostics(ds);
  ASSERT_EQ(ds.size(), 1u) << formatDiagnostics(ds);
  EXPECT_TRUE(contains(ds[0].message, "vNormal")) << ds[0].message;
}

TEST(Interface, MismatchedPairIsReported) {
  const Words vs = test::compileOk(Stage::Vertex, kVertex);
  const char* wrongType = R"(#version 310 es
precision highp float;
layout(location = 0) in vec4 vNormal;
layout(location = 1) in mediump vec4 vColor;
layout(location = 2) in vec2 vMissing;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vNormal + vColor + vMissing.xyxy; }
)";
  const Words fs = test::compileOk(Stage::Fragment, wrongType);
  const auto ds = checkStageInterfaces(vs, fs);
  ASSERT_TRUE(hasErrors(ds));
  const std::string text = formatDiagnostics(ds);
  EXPECT_TRUE(contains(text, "type mismatch")) << text;
  EXPECT_TRUE(contains(text, "vMissing")) << text;
  // removeUnusedVertexOutputs refuses the pair too.
  EXPECT_FALSE(removeUnusedVertexOutputs(vs, fs).ok());
}

TEST(Interface, LocationMismatchIsReported) {
  const Words vs = test::compileOk(Stage::Vertex, kVertex);
  const char* swapped = R"(#version 310 es
precision highp float;
layout(location = 1) in vec3 vNormal;
layout(location = 0) in mediump vec4 vColor;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(vNormal, 1.0) + vColor; }
)";
  const auto ds = checkStageInterfaces(vs, test::compileOk(Stage::Fragment, swapped));
  EXPECT_TRUE(contains(formatDiagnostics(ds), "location mismatch")) << formatDiagnostics(ds);
}

TEST(Interface, WrongStagesAndGarbageAreErrors) {
  const Pair p = specializedPair(true);
  EXPECT_FALSE(removeUnusedVertexOutputs(p.fs, p.vs).ok());
  EXPECT_FALSE(removeUnusedVertexOutputs({}, p.fs).ok());
  EXPECT_TRUE(hasErrors(checkStageInterfaces(p.vs, {1, 2, 3})));
}

TEST(Reflect, VertexAttributesUniformsAndOutputs) {
  Result<Reflection> r = reflect(test::compileOk(Stage::Vertex, kVertex));
  ASSERT_TRUE(r.ok()) << formatDiagnostics(r.diagnostics);
  const Reflection& v = r.value;
  EXPECT_EQ(v.stage, Stage::Vertex);
  ASSERT_EQ(v.inputs.size(), 3u);
  EXPECT_EQ(v.inputs[0].name, "aPos");
  EXPECT_EQ(v.inputs[0].type, "vec3");
  EXPECT_EQ(v.inputs[0].location, 0u);
  EXPECT_EQ(v.inputs[2].name, "aColor");
  EXPECT_EQ(v.inputs[2].type, "vec4");
  EXPECT_EQ(v.inputs[2].location, 2u);
  ASSERT_EQ(v.outputs.size(), 2u);
  EXPECT_EQ(v.outputs[1].name, "vColor");
  EXPECT_TRUE(v.outputs[1].relaxedPrecision);
  EXPECT_FALSE(v.outputs[0].relaxedPrecision);
  ASSERT_EQ(v.uniforms.size(), 2u);
  EXPECT_EQ(v.uniforms[0].name, "uMvp");
  EXPECT_EQ(v.uniforms[0].type, "mat4");
  EXPECT_EQ(v.uniforms[1].type, "mat3");
}

TEST(Reflect, BlocksSamplersAndBindByName) {
  const char* src = R"(#version 310 es
precision highp float;
layout(std140) uniform Material { vec4 albedo; float roughness; mat4 m; vec2 offs[3]; } material;
uniform sampler2D uDepth;
uniform mediump samplerCube uEnv;
in vec2 uv;
layout(location = 0) out vec4 c;
void main() {
  c = material.albedo * material.roughness * (material.m * texture(uDepth, uv)) *
      texture(uEnv, vec3(uv, material.offs[2].x));
}
)";
  Result<Reflection> r = reflect(test::compileOk(Stage::Fragment, src));
  ASSERT_TRUE(r.ok()) << formatDiagnostics(r.diagnostics);
  const Reflection& f = r.value;
  ASSERT_EQ(f.uniformBlocks.size(), 1u);
  const UniformBlock& b = f.uniformBlocks[0];
  EXPECT_EQ(b.name, "Material");
  EXPECT_EQ(b.instanceName, "material");
  ASSERT_EQ(b.members.size(), 4u);
  EXPECT_EQ(b.members[0].name, "albedo");
  EXPECT_EQ(b.members[0].offset, 0u);
  EXPECT_EQ(b.members[1].offset, 16u);
  EXPECT_EQ(b.members[2].offset, 32u);  // std140: mat4 aligned to 16
  EXPECT_EQ(b.members[2].type, "mat4");
  EXPECT_EQ(b.members[2].matrixStride, 16u);
  EXPECT_EQ(b.members[3].offset, 96u);
  EXPECT_EQ(b.members[3].arraySize, 3u);
  EXPECT_EQ(b.members[3].arrayStride, 16u);  // std140: vec2[] strides 16
  EXPECT_EQ(b.size, 144u);
  ASSERT_EQ(f.samplers.size(), 2u);
  EXPECT_EQ(f.samplers[0].type == "sampler2D" ? f.samplers[0].name : f.samplers[1].name, "uDepth");
  EXPECT_NE(f.samplers[0].binding, f.samplers[1].binding);
  EXPECT_EQ(f.bindByName, (std::vector<std::string>{"Material", "uDepth", "uEnv"}));
  ASSERT_EQ(f.inputs.size(), 1u);
  EXPECT_EQ(f.inputs[0].type, "vec2");
}

TEST(Reflect, GarbageIsAnError) {
  EXPECT_FALSE(reflect({}).ok());
  EXPECT_FALSE(reflect({0x07230203u, 1, 2, 3, 4, 5}).ok());
}

}  // namespace
}  // namespace jcf::spirv
