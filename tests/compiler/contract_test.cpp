// The bundle is the contract: every valid JCF compiles to a bundle the runtime accepts. The
// plan is reconciled with the specialized programs (what they no longer read is dropped), each
// uniform carries its meaning, and checkExecutable refuses what a device could not run.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "compile_test_support.h"
#include "jcf/bundle/codec.h"
#include "jcf/bundle/executable.h"
#include "jcf/bundle/lookup.h"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/inspect.hpp"
#include "shaders/embedded_shaders.h"

namespace jcf::testing {
namespace {

// A bundle that survives the trip the device makes: written, read back, proven to run.
void expectAccepted(const bundle::Bundle& b) {
  auto read = bundle::readBundle(bundle::writeBundle(b));
  ASSERT_EQ(read.error, "");
  EXPECT_EQ(bundle::checkExecutable(*read.bundle), "");
}

std::string withLight(const std::string& shader, const std::string& light,
                      const std::string& post = "[]", const std::string& extra = "") {
  return R"({"mapping": {"atom": "s", "connector": "s", "post_effects": )" + post +
         R"(}, "shaders": [{"name": "s", )" + shader + "}" + extra + R"(], "lights": [)" + light +
         "]}";
}

TEST(Contract, ShadowOfStrengthZeroIsNoShadowAtAll) {
  for (const char* shader : {R"("shader": "basic")", R"("shader": "toon")"})
    for (const char* movable : {"false", "true"}) {
      auto out = compileText(withLight(
          shader,
          std::string(
              R"({"type": "directional", "position": [1, 1, 1], "shadow": "hard", "strength": 0, "movable": )") +
              movable + "}"));
      ASSERT_TRUE(out.ok());
      const bundle::Bundle& b = out.bundle;
      EXPECT_FALSE(hasTarget(b, "shadow0")) << shader << " movable " << movable;
      for (const auto& pass : b.passes) {
        EXPECT_NE(pass.kind, bundle::PassKind::Shadow);
        EXPECT_TRUE(pass.inputs.empty()) << pass.name;
      }
      for (const auto& p : b.programs) {
        EXPECT_TRUE(p.samplers.empty()) << p.name;
        EXPECT_EQ(countOf(p.fragmentSource, "uShadow"), 0u) << p.name;
      }
      for (const auto& l : b.lights) EXPECT_FALSE(l.castsShadow);
      expectAccepted(b);
    }
}

TEST(Contract, SsaoOfIntensityZeroIsNoSsaoAtAll) {
  auto out = compileText(withLight(
      R"("shader": "basic")", R"({"type": "directional", "position": [1, 1, 1]})", R"(["ao"])",
      R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"intensity": 0}})"));
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(out.bundle.passes.size(), 2u);  // atoms and connectors, straight into the output
  EXPECT_FALSE(hasTarget(out.bundle, "scene.normal"));
  EXPECT_FALSE(hasTarget(out.bundle, "noise"));
  EXPECT_TRUE(out.bundle.noiseTexture.empty());
  bool said = false;
  for (const auto& s : out.plan.skipped) said = said || s.find("intensity 0") != std::string::npos;
  EXPECT_TRUE(said);
  expectAccepted(out.bundle);
}

// Found by the property test: an effect listed twice gave two passes one name.
TEST(Contract, AnEffectListedTwiceGetsUniquePassNames) {
  auto out = compileText(withLight(R"("shader": "basic")",
                                   R"({"type": "directional", "position": [1, 1, 1]})",
                                   R"(["ao", "ao"])", R"(, {"name": "ao", "shader": "ssaoPost"})"));
  ASSERT_TRUE(out.ok());
  std::set<std::string> names;
  for (const auto& p : out.bundle.passes) EXPECT_TRUE(names.insert(p.name).second) << p.name;
  EXPECT_NE(findPass(out.bundle, "ao#2.apply"), nullptr);
  expectAccepted(out.bundle);
}

TEST(Contract, EveryUniformOfThePaperBundlesHasTheMeaningOfItsName) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    auto b = compilePaperConfig(name).bundle;
    EXPECT_EQ(bundle::checkExecutable(b), "") << name;
    for (const auto& p : b.programs)
      for (const auto& u : p.uniforms) {
        using M = bundle::UniformMeaning;
        static const std::map<std::string, M> byName{
            {"uModelView", M::ModelView},       {"uProj", M::Projection},
            {"uFrame", M::MoleculeFrame},       {"uNearFar", M::NearFar},
            {"uProjScale", M::ProjectionScale}, {"uTexelSize", M::TexelSize},
            {"uAoTexelSize", M::TexelSize},     {"uTargetTexel", M::TexelSize},
            {"uDrawnSphere", M::DrawnSphere}};
        auto it = byName.find(u.name);
        if (it != byName.end()) {
          EXPECT_EQ(u.meaning, it->second) << name << " " << p.name << " " << u.name;
        } else if (u.name.starts_with("uLight")) {
          M m = u.name.ends_with("Position") ? M::LightPosition : M::LightColor;
          EXPECT_EQ(u.meaning, m) << u.name;
          EXPECT_EQ(u.argument, static_cast<std::uint32_t>(u.name[6] - '0')) << u.name;
        } else {
          EXPECT_EQ(u.meaning, M::ShadowMatrix) << u.name;
          EXPECT_EQ("uShadowMatrix" + std::to_string(u.argument), u.name);
        }
      }
  }
}

// A movable light is uniforms the runtime feeds; a baked one is constants in the code, with no
// uniform that could move it (Future: light 0 baked with a shadow, light 1 movable).
TEST(Contract, OnlyMovableLightsHaveUniformsToMove) {
  auto b = compilePaperConfig("future").bundle;
  std::set<std::uint32_t> movable, fed;
  for (const auto& l : b.lights)
    if (l.movable) movable.insert(l.slot);
  for (const auto& p : b.programs)
    for (const auto& u : p.uniforms)
      if (u.meaning == bundle::UniformMeaning::LightPosition ||
          u.meaning == bundle::UniformMeaning::LightColor)
        fed.insert(u.argument);
  EXPECT_EQ(movable, (std::set<std::uint32_t>{1}));
  EXPECT_EQ(fed, movable);
}

TEST(Contract, TexelSizesNameTheTargetTheyMeasure) {
  auto b = compilePaperConfig("advertisement").bundle;
  const bundle::Program* apply = testing::findProgram(b, "dof.compose+ssao.apply");
  ASSERT_NE(apply, nullptr);
  auto texelTarget = [&](const bundle::Program& p, const std::string& uniform) -> std::string {
    for (const auto& u : p.uniforms)
      if (u.name == uniform && u.meaning == bundle::UniformMeaning::TexelSize)
        return b.targets.at(u.argument).name;
    return "(none)";
  };
  EXPECT_EQ(texelTarget(*apply, "uAoTexelSize"), "ssao.ao");
  const bundle::Program* blur = testing::findProgram(b, "dof.blur.h");
  ASSERT_NE(blur, nullptr);
  EXPECT_EQ(texelTarget(*blur, "uTexelSize"), "dof.far.h");
  // The drawn bounds snap to the pixels of a target of the pass's size: the output at full
  // resolution, the first half-resolution target at half (one program for every target of
  // the size).
  EXPECT_EQ(texelTarget(*apply, "uTargetTexel"), "output");
  EXPECT_EQ(texelTarget(*blur, "uTargetTexel"), "dof.far");
}

// A name is one id and an id one name across every uber-shader, so the planner's names (which
// the builder resolves per stage) can never mean different decisions in different files.
TEST(Contract, SpecializationConstantNamesAndIdsAreOneToOne) {
  std::map<std::string, std::uint32_t> idOf;
  std::map<std::uint32_t, std::string> nameOf;
  for (auto path : shaders::shaderPaths()) {
    std::string p(path);
    auto stage = p.ends_with(".vert") ? spirv::Stage::Vertex : spirv::Stage::Fragment;
    // The DoF shaders need their generated tables to compile; any valid ones will do.
    spirv::Defines defines{{"DOF_HAS_NEAR", "1"},
                           {"DOF_HAS_FAR", "1"},
                           {"DOF_NEAR_TAPS", "vec2(0.0, 1.0)"},
                           {"DOF_FAR_TAPS", "vec2(0.0, 1.0)"},
                           {"SSAO_KERNEL", "vec3(0.0, 0.0, 1.0)"}};
    auto spirv = spirv::compileToSpirv(stage, *shaders::findShaderSource(path), p, defines);
    ASSERT_TRUE(spirv.ok()) << p << "\n" << spirv::formatDiagnostics(spirv.diagnostics);
    for (const auto& c : spirv::listSpecConstants(spirv.value)) {
      auto [i, newName] = idOf.emplace(c.name, c.specId);
      EXPECT_EQ(i->second, c.specId) << c.name << " in " << p;
      auto [n, newId] = nameOf.emplace(c.specId, c.name);
      EXPECT_EQ(n->second, c.name) << "id " << c.specId << " in " << p;
    }
  }
  EXPECT_GT(idOf.size(), 60u);
}

TEST(Contract, EveryConstantThePlannerSetsIsDeclaredUnderThatName) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    auto out = compilePaperConfig(name);
    for (const auto& request : out.plan.programs) {
      std::set<std::string> declared;
      for (const auto& path : {request.vertexShader, request.fragmentShader}) {
        auto stage = path.ends_with(".vert") ? spirv::Stage::Vertex : spirv::Stage::Fragment;
        auto spirv =
            spirv::compileToSpirv(stage, *shaders::findShaderSource(path), path, request.defines);
        ASSERT_TRUE(spirv.ok()) << path;
        for (const auto& c : spirv::listSpecConstants(spirv.value)) declared.insert(c.name);
      }
      for (const auto& [constant, value] : request.constants)
        EXPECT_TRUE(declared.count(constant)) << request.name << " sets " << constant;
    }
  }
}

// checkExecutable on damaged copies of a real bundle: each names the pass and the problem.
class Executable : public ::testing::Test {
 protected:
  void SetUp() override { b_ = compilePaperConfig("advertisement").bundle; }
  bundle::Pass& pass(const std::string& name) {
    for (auto& p : b_.passes)
      if (p.name == name) return p;
    throw std::runtime_error("no pass " + name);
  }
  void expectRefused(const std::string& fragment) {
    std::string e = bundle::checkExecutable(b_);
    EXPECT_NE(e.find(fragment), std::string::npos) << e;
  }
  bundle::Bundle b_;
};

TEST_F(Executable, TheCompiledBundleRuns) { EXPECT_EQ(bundle::checkExecutable(b_), ""); }

TEST_F(Executable, AnUnfedSamplerIsRefused) {
  pass("dof.compose+ssao.apply").inputs.pop_back();
  expectRefused(
      "pass 9 'dof.compose+ssao.apply' (program 'dof.compose+ssao.apply'): sampler 'uAo' "
      "is never fed");
}

TEST_F(Executable, FilteredDepthIsRefused) {
  for (auto& in : pass("ssao.occlusion").inputs)
    if (bundle::isDepth(b_.targets[in.target].format)) in.state.filter = bundle::Filter::Linear;
  expectRefused("depth is not filterable");
}

TEST_F(Executable, ReadingBeforeWritingIsRefused) {
  std::swap(b_.passes[0], b_.passes[4]);
  b_.renderPasses = bundle::separateRenderPasses(b_);
  expectRefused("reads a target which nothing cleared or wrote");
}

// The render-pass plan is proved too: what a render pass invalidates is never read again before
// something rewrites it, and a render pass binds one framebuffer that only its first pass clears.
TEST_F(Executable, ReadingAnInvalidatedTargetIsRefused) {
  const std::uint32_t depth = bundle::findTarget(b_, "scene.depth");
  for (auto& group : b_.renderPasses)
    if (b_.passes[group.firstPass].depthTarget == depth) group.invalidate.push_back(depth);
  expectRefused("reads a target which render pass");
  expectRefused("invalidated");
}

TEST_F(Executable, InvalidatingTheOutputIsRefused) {
  b_.renderPasses.back().invalidate.push_back(bundle::outputTarget(b_));
  expectRefused("invalidates the output");
}

TEST_F(Executable, InvalidatingAnotherPassesTargetIsRefused) {
  b_.renderPasses.front().invalidate.push_back(bundle::findTarget(b_, "scene.color"));
  expectRefused("which it does not draw into or resolve");
}

TEST_F(Executable, ARenderPassHasOneFramebuffer) {
  b_.renderPasses = {{0, static_cast<std::uint32_t>(b_.passes.size()), {}}};
  expectRefused("draws into other attachments than");
}

TEST_F(Executable, OnlyTheFirstPassOfARenderPassClears) {
  for (const auto& group : b_.renderPasses)
    if (group.passCount > 1) {
      b_.passes[group.firstPass + 1].clearDepth = true;
      break;
    }
  expectRefused("clears depth after the render pass began");
}

TEST_F(Executable, EveryPassNeedsARenderPass) {
  b_.renderPasses.pop_back();
  expectRefused("the render passes do not cover the passes");
}

TEST_F(Executable, AttributesMustMatchTheObject) {
  pass("atom").object = bundle::DrawObject::Connectors;
  expectRefused("is not fed for this object");
}

TEST_F(Executable, HalfFloatAttachmentsAreRefused) {
  b_.targets[bundle::findTarget(b_, "scene.color")].format = bundle::TargetFormat::Rgba16F;
  expectRefused("not renderable in core ES 3.0");
}

TEST_F(Executable, AShadowSamplerNeedsAComparison) {
  auto future = compilePaperConfig("future").bundle;
  for (auto& p : future.passes)
    for (auto& in : p.inputs) in.state.compare = bundle::DepthCompare::None;
  EXPECT_NE(bundle::checkExecutable(future).find("a sampler2DShadow needs a depth comparison"),
            std::string::npos);
}

TEST_F(Executable, AMeaningMustFitTheType) {
  b_.programs[bundle::findProgram(b_, "dof.compose+ssao.apply")].uniforms.at(0).meaning =
      bundle::UniformMeaning::ShadowMatrix;
  expectRefused("its meaning needs mat4");
}

TEST_F(Executable, TheOutputMustBeWritten) {
  b_.passes.pop_back();
  b_.renderPasses.pop_back();
  expectRefused("no pass writes the output");
}

// The bundle says how far hull passes draw outside the objects, so the runtime frames and clips
// around the grown hulls without reading a shader property: the largest over the hull passes,
// atoms hull_size x radius, connectors sqrt(2) hull_size x radius (their caps grow too).
TEST(Contract, CameraSaysHowFarHullsReachOutsideTheObjects) {
  auto reachOf = [](const std::string& config) {
    return compileText(config).bundle.camera.hullReach;
  };
  auto toon = [](const std::string& name, double hull) {
    return R"({"name": ")" + name + R"(", "shader": "toon", "properties": {"hull_size": )" +
           std::to_string(hull) + "}}";
  };
  auto twoShaders = [&](double atomHull, double connectorHull) {
    return R"({"camera": {}, "mapping": {"atom": "a", "connector": "c", "post_effects": []},
               "shaders": [)" +
           toon("a", atomHull) + ", " + toon("c", connectorHull) +
           R"(], "lights": [{"type": "directional", "position": [1, 1, 1]}]})";
  };
  EXPECT_EQ(reachOf(twoShaders(1.0, 0.5)), 1.0f);
  EXPECT_FLOAT_EQ(reachOf(twoShaders(0.25, 1.0)), std::sqrt(2.0f));
  EXPECT_EQ(reachOf(twoShaders(0.0, 0.0)), 0.0f);  // no hull pass
  EXPECT_EQ(reachOf(singleShaderConfig(R"("shader": "basic")")), 0.0f);
}

}  // namespace
}  // namespace jcf::testing
