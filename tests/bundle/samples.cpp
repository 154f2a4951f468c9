#include "samples.h"

#include <cstdint>
#include <span>
#include <string_view>

#include "jcf/bundle/checksum.h"

namespace jcf::bundle::testing {
namespace {

std::array<std::uint8_t, 32> hashOf(std::string_view text) {
  return sha256(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace

Bundle fullBundle() {
  Bundle b;
  b.compilerVersion = "jcfc 0.1.0-test+g1234abc";
  b.sourceHash = hashOf("{\"camera\": {\"orthographic\": true}}");
  b.sourceName = "future.json";

  b.camera.orthographic = true;
  b.camera.background = {0.125f, 0.25f, 0.5f};
  b.camera.fovDegrees = 55.5f;
  b.camera.margin = 1.25f;
  b.camera.direction = {0.3f, -0.2f, -0.9f};
  b.camera.up = {0.0f, 0.8f, 0.2f};
  b.camera.hullReach = 0.6363961f;  // toon hull_size 0.45 on connectors: 0.45 * sqrt(2)

  b.lights.push_back(
      {0, LightKind::Directional, {0.5f, 1.0f, 0.25f}, {2.0f, 1.9f, 1.8f}, false, true, 0.75f});
  b.lights.push_back(
      {2, LightKind::Point, {-3.0f, 4.0f, -5.0f}, {0.1f, 0.2f, 0.3f}, true, true, 0.5f});
  b.lights.push_back(
      {3, LightKind::Point, {1.0f, -1.0f, 2.0f}, {0.0f, 0.0f, 0.0f}, true, false, -0.0f});

  // Indices below: targets 0 shadow0, 1 shadow2, 2 color, 3 depth, 4 ao, 5 ldr, 6 output,
  // 7 noise; programs 0 shadow_atom, 1 toon_atom, 2 ssao, 3 compose.
  b.targets.push_back({"shadow0", TargetFormat::Depth24, TargetRole::Rendered, 1, 1024});
  b.targets.push_back({"shadow2", TargetFormat::Depth24, TargetRole::Rendered, 1, 512});
  b.targets.push_back({"color", TargetFormat::Rgba16F, TargetRole::Rendered, 1, 0});
  b.targets.push_back({"depth", TargetFormat::Depth24, TargetRole::Rendered, 1, 0});
  b.targets.push_back({"ao", TargetFormat::R8, TargetRole::Rendered, 2, 0});
  b.targets.push_back({"ldr", TargetFormat::Rgba8, TargetRole::Rendered, 4, 0});
  b.targets.push_back({"output", TargetFormat::Rgba8, TargetRole::Output, 1, 0});
  b.targets.push_back({"noise", TargetFormat::Rgba8, TargetRole::NoiseData, 1, 4});
  b.targets.push_back({"msaa", TargetFormat::Rgba8, TargetRole::Rendered, 4, 0, 4});  // 8

  Program shadow;  // all vectors empty
  shadow.name = "shadow_atom";
  shadow.vertexSource = "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n";
  shadow.fragmentSource = "#version 300 es\nvoid main() {}\n";
  shadow.variantKey = "";
  b.programs.push_back(shadow);

  Program toon;
  toon.name = "toon_atom";
  toon.variantKey = "toon steps=4 outline shadows=2";
  toon.vertexSource =
      "#version 300 es\n// Ünïcødé ✓ 分子 🧪\nin vec3 aPos;\nvoid main() { gl_Position = "
      "vec4(aPos, 1.0); }\n";
  toon.fragmentSource =
      "#version 300 es\nprecision highp float;\nout vec4 o;\n// «toon» — ≥4 steps\nvoid main() { "
      "o = vec4(1.0); }\n";
  toon.attributes = {{"aPos", 0, "vec3"}, {"aRadius", 1, "float"}, {"aColor", 5, "vec4"}};
  toon.samplers = {{"uShadowMap0", "sampler2DShadow", 0}, {"uShadowMap2", "sampler2DShadow", 3}};
  toon.uniformBlocks = {{"Camera", 0, 128}, {"Lights", 1, 272}};
  toon.uniforms = {{"uModelView", "mat4", 0, UniformMeaning::ModelView, 0},
                   {"uLightPos", "vec3", 0, UniformMeaning::LightPosition, 2},
                   {"uLightColor", "vec3", 0, UniformMeaning::LightColor, 3},
                   {"uShadow", "mat4", 2, UniformMeaning::ShadowMatrix, 2}};
  toon.values = {{"uSteps", ValueType::Int, 1, {4.0f}},
                 {"uRamp", ValueType::Vec4, 2, {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f}},
                 {"uEdge", ValueType::Vec2, 1, {1.5f, -2.5f}}};
  b.programs.push_back(toon);

  Program ssao;
  ssao.name = "ssao";
  ssao.variantKey = "samples=16 radius=0.5";
  ssao.vertexSource = "#version 300 es\nvoid main() {}\n";
  ssao.fragmentSource = "#version 300 es\nuniform sampler2D uDepth;\nvoid main() {}\n";
  ssao.samplers = {{"uDepth", "sampler2D", 0}, {"uNoise", "sampler2D", 1}};
  ssao.uniforms = {{"uTexel", "vec2", 0, UniformMeaning::TexelSize, 3},
                   {"uNearFar", "vec2", 0, UniformMeaning::NearFar, 0}};
  ssao.values = {{"uKernel", ValueType::Vec3, 2, {1, 2, 3, 4, 5, 6}},
                 {"uProj", ValueType::Mat4, 1, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
                 {"uRadius", ValueType::Float, 1, {0.5f}}};
  b.programs.push_back(ssao);

  Program compose;
  compose.name = "compose";
  compose.variantKey = "ao+tonemap";
  compose.vertexSource = "#version 300 es\n/* ∑ λ → ∞ */\nvoid main() {}\n";
  compose.fragmentSource = "#version 300 es\n// Grüße\nvoid main() {}\n";
  compose.samplers = {{"uColor", "sampler2D", 0}, {"uAo", "sampler2D", 1}};
  compose.uniforms = {{"uFrame", "vec4", 1, UniformMeaning::MoleculeFrame, 0}};
  b.programs.push_back(compose);

  const SamplerState shadowCompare{Filter::Linear, Wrap::ClampToEdge, DepthCompare::LessOrEqual};
  const SamplerState nearest{Filter::Nearest, Wrap::ClampToEdge, DepthCompare::None};

  Pass shadowPass;
  shadowPass.name = "shadow0.atom";
  shadowPass.kind = PassKind::Shadow;
  shadowPass.program = 0;
  shadowPass.object = DrawObject::Atoms;
  shadowPass.depthTarget = 0;
  shadowPass.clearDepth = true;
  shadowPass.cull = CullMode::Front;
  shadowPass.lightSlot = 0;
  b.passes.push_back(shadowPass);
  shadowPass.name = "shadow2.atom";
  shadowPass.depthTarget = 1;
  shadowPass.lightSlot = 2;
  b.passes.push_back(shadowPass);

  Pass surface;
  surface.name = "surface.atom";
  surface.kind = PassKind::Surface;
  surface.program = 1;
  surface.object = DrawObject::Atoms;
  surface.colorTargets = {{2, ColorClear::Background}};
  surface.depthTarget = 3;
  surface.inputs = {{0, 0, shadowCompare}, {1, 1, shadowCompare}};
  surface.clearDepth = true;
  b.passes.push_back(surface);

  Pass hull;
  hull.name = "hull.connector";
  hull.kind = PassKind::Hull;
  hull.program = 0;
  hull.object = DrawObject::Connectors;
  hull.colorTargets = {{2, ColorClear::Keep}};
  hull.depthTarget = 3;
  hull.depthWrite = false;
  hull.cull = CullMode::Front;
  hull.alphaToCoverage = true;
  b.passes.push_back(hull);

  Pass ao;
  ao.name = "ssao";
  ao.kind = PassKind::Fullscreen;
  ao.program = 2;
  ao.colorTargets = {{4, ColorClear::Transparent}};
  ao.inputs = {{0, 3, nearest}, {1, 7, {Filter::Nearest, Wrap::Repeat, DepthCompare::None}}};
  ao.depthTest = false;
  ao.depthWrite = false;
  ao.cull = CullMode::None;
  b.passes.push_back(ao);

  Pass out;
  out.name = "compose";
  out.kind = PassKind::Fullscreen;
  out.program = 3;
  out.colorTargets = {{6, ColorClear::Background}, {5, ColorClear::Keep}};
  out.inputs = {{0, 2, {}}, {1, 4, {}}};
  out.depthTest = false;
  out.cull = CullMode::None;
  b.passes.push_back(out);

  Pass resolve;
  resolve.name = "msaa.resolve";
  resolve.kind = PassKind::Resolve;
  resolve.program = kNoIndex;
  resolve.resolves = {{8, 5}};
  b.passes.push_back(resolve);
  // The hull continues the surface's render pass; the resolve spends its source.
  b.renderPasses = {{0, 1, {}}, {1, 1, {}}, {2, 2, {}}, {4, 1, {}}, {5, 1, {}}, {6, 1, {8}}};

  b.noiseSize = 4;
  for (int i = 0; i < 4 * 4 * 4; ++i)
    b.noiseTexture.push_back(static_cast<std::uint8_t>(i * 37 + 11));
  return b;
}

Bundle smallBundle() {
  Bundle b;
  b.compilerVersion = "jcfc 1.0";
  b.sourceHash = hashOf("abc");
  b.sourceName = "a.json";
  b.camera.orthographic = false;
  b.lights.push_back({1, LightKind::Point, {1, 2, 3}, {1, 1, 1}, true, false, 1.0f});
  b.targets.push_back({"ao", TargetFormat::R8, TargetRole::Rendered, 2, 0});
  b.targets.push_back({"output", TargetFormat::Rgba8, TargetRole::Output, 1, 0});
  Program p;
  p.name = "post";
  p.vertexSource = "v";
  p.fragmentSource = "f";
  p.samplers = {{"uAo", "sampler2D", 0}};
  p.uniforms = {{"uTexel", "vec2", 0, UniformMeaning::TexelSize, 0}};
  p.values = {{"uK", ValueType::Vec2, 1, {0.5f, 2.0f}}};
  p.variantKey = "k";
  b.programs.push_back(p);
  Pass pass;
  pass.name = "post";
  pass.kind = PassKind::Fullscreen;
  pass.program = 0;
  pass.colorTargets = {{1, ColorClear::Background}};
  pass.inputs = {{0, 0, {}}};
  b.passes.push_back(pass);
  b.renderPasses = {{0, 1, {}}};
  b.noiseSize = 1;
  b.noiseTexture = {1, 2, 3, 4};
  return b;
}

}  // namespace jcf::bundle::testing
