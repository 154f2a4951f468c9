// The render passes jcfc plans (pipeline/render_passes.cpp) and what the plan feeds them: one
// framebuffer bind for draws that share attachments, invalidation of what nothing reads again,
// 16-bit depth where its step is fine enough, and program names that never collide.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "compile_test_support.h"
#include "jcf/bundle/executable.h"
#include "jcf/bundle/lookup.h"
#include "plan/depth_format.h"

namespace jcf::testing {
namespace {

std::vector<std::string> namesOf(const bundle::Bundle& b, const std::vector<std::uint32_t>& t) {
  std::vector<std::string> out;
  for (std::uint32_t i : t) out.push_back(b.targets.at(i).name);
  return out;
}

const bundle::RenderPass& renderPassOf(const bundle::Bundle& b, const std::string& pass) {
  for (const auto& group : b.renderPasses)
    for (std::uint32_t i = group.firstPass; i < group.firstPass + group.passCount; ++i)
      if (b.passes[i].name == pass) return group;
  throw std::runtime_error("no render pass holds " + pass);
}

std::string withMsaa4(std::string config) {
  config.insert(config.find("\"camera\": {") + 11, " \"msaa\": 4,");
  return config;
}

std::string paperText(const std::string& name) {
  std::ifstream in(configPath(name));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Education's four draws (atoms, their hulls, bonds, their hulls) share the multisampled colour
// and depth: one render pass, which discards the depth; the resolve discards the samples.
TEST(RenderPassPlan, DrawsThatShareAttachmentsAreOneRenderPass) {
  const bundle::Bundle b = compileText(withMsaa4(paperText("education"))).bundle;
  const bundle::RenderPass& draws = renderPassOf(b, "atom");
  EXPECT_EQ(draws.passCount, 4u);
  EXPECT_EQ(b.passes[draws.firstPass + 3].name, "connector.hull");
  EXPECT_EQ(namesOf(b, draws.invalidate), (std::vector<std::string>{"msaa.depth"}));
  EXPECT_EQ(namesOf(b, renderPassOf(b, "msaa.resolve").invalidate),
            (std::vector<std::string>{"msaa.color"}));
  EXPECT_TRUE(renderPassOf(b, "present").invalidate.empty()) << "the output is never discarded";
  EXPECT_EQ(bundle::checkExecutable(b), "");
}

// Single-sampled with SSAO the hulls write "no surface" into the normals the surfaces write, so
// all four draws keep one framebuffer (the MSAA prepass does the same for its hulls).
TEST(RenderPassPlan, SingleSampledHullsShareTheSurfacesNormalTarget) {
  const std::string toon =
      R"("shader": "toon", "properties": {"hull_size": 0.3, "color": [0, 0, 0]})";
  const std::string ssao = R"(, {"name": "ao", "shader": "ssaoPost", "properties": {}})";
  const bundle::Bundle b = compileText(singleShaderConfig(toon, ssao, R"(["ao"])")).bundle;
  EXPECT_EQ(colorTargetsOf(b, *findPass(b, "atom.hull")),
            (std::vector<std::string>{"scene.color", "scene.normal"}));
  EXPECT_EQ(renderPassOf(b, "atom").passCount, 4u);
  const bundle::Program& hull = b.programs[findPass(b, "atom.hull")->program];
  EXPECT_EQ(countOf(hull.fragmentSource, "oNormal = vec4(0.0)"), 1u) << hull.fragmentSource;
  EXPECT_EQ(bundle::checkExecutable(b), "");
}

// A JCF shader name may be any string: one that makes a surface program's name equal to the
// shadow program's gets a name of its own, and each pass draws with its own program.
TEST(RenderPassPlan, ProgramNamesFromShaderNamesNeverCollide) {
  std::string future = paperText("future");
  const std::string from = "\"name\": \"future\"";
  future.replace(future.find(from), from.size(), "\"name\": \"shadow.ortho\"");
  future.replace(future.find("\"atom\": \"future\""), 16, "\"atom\": \"shadow.ortho\"");
  const bundle::Bundle b = compileText(future).bundle;
  EXPECT_EQ(programOf(b, *findPass(b, "shadow0.atom")), "atom.shadow.ortho");
  EXPECT_EQ(programOf(b, *findPass(b, "atom")), "atom.shadow.ortho#2");
  EXPECT_EQ(bundle::checkExecutable(b), "");
}

TEST(RenderPassPlan, SixteenBitDepthWhereItsStepIsFine) {
  Camera camera;  // the paper's 40 degrees, margin 1.1
  EXPECT_LT(plan::sceneDepth16Step(camera), plan::kMaxDepth16Step);
  EXPECT_EQ(plan::sceneDepthFormat(camera), bundle::TargetFormat::Depth16);
  camera.fov = 90;
  EXPECT_GT(plan::sceneDepth16Step(camera), plan::kMaxDepth16Step);
  EXPECT_EQ(plan::sceneDepthFormat(camera), bundle::TargetFormat::Depth24);
  camera.orthographic = true;
  EXPECT_EQ(plan::sceneDepthFormat(camera), bundle::TargetFormat::Depth16);
  Light light;
  light.type = LightType::Directional;
  EXPECT_EQ(plan::shadowMapFormat(light), bundle::TargetFormat::Depth16);
  light.type = LightType::Point;  // a perspective map whose near plane may come close
  EXPECT_EQ(plan::shadowMapFormat(light), bundle::TargetFormat::Depth24);
}

// The proof refuses what the runtime could not execute as planned.
TEST(RenderPassPlan, ResolvingOneSourceTwiceIsRefused) {
  bundle::Bundle b = compileText(withMsaa4(paperText("education"))).bundle;
  for (auto& p : b.passes)
    if (p.kind == bundle::PassKind::Resolve) p.resolves.push_back(p.resolves.front());
  EXPECT_NE(bundle::checkExecutable(b).find("resolves a source a second time"), std::string::npos)
      << bundle::checkExecutable(b);
}

TEST(RenderPassPlan, ADrawnBoundsPassKeepsOnlyWhatIsDefined) {
  bundle::Bundle b = compileText(withMsaa4(paperText("education"))).bundle;
  for (auto& p : b.passes)
    if (p.name == "present") p.colorTargets.front().clear = bundle::ColorClear::Keep;
  b.renderPasses = bundle::separateRenderPasses(b);
  EXPECT_NE(bundle::checkExecutable(b).find("draws over 'output', which nothing cleared"),
            std::string::npos)
      << bundle::checkExecutable(b);
}

}  // namespace
}  // namespace jcf::testing
