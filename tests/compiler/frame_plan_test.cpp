// The frame plan leaves out everything the JCF does not call for (issue: "skip what the scene
// does not need"), checked on the bundles of the paper's configs and small variations.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "compile_test_support.h"
#include "jcf/bundle/validate.h"
#include "plan/surface_constants.h"

namespace jcf::testing {
namespace {

std::vector<std::string> passNames(const bundle::Bundle& b) {
  std::vector<std::string> names;
  for (const auto& p : b.passes) names.push_back(p.name);
  return names;
}

TEST(FramePlan, PaperConfigsCompileToValidBundles) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    auto out = compilePaperConfig(name);
    ASSERT_TRUE(out.ok()) << name;
    EXPECT_EQ(bundle::validateBundle(out.bundle), "") << name;
  }
}

TEST(FramePlan, ScientificIsOneSurfacePassPerObjectStraightIntoTheOutput) {
  auto b = compilePaperConfig("scientific").bundle;
  EXPECT_EQ(passNames(b), (std::vector<std::string>{"atom", "connector"}));
  ASSERT_EQ(b.targets.size(), 2u);  // the output and its depth, nothing else
  EXPECT_EQ(b.targets[0].role, bundle::TargetRole::Output);
  for (const auto& pass : b.passes) {
    EXPECT_EQ(colorTargetsOf(b, pass), (std::vector<std::string>{"output"}));
    EXPECT_EQ(depthTargetOf(b, pass), "output.depth");
    EXPECT_TRUE(pass.inputs.empty());
  }
  for (const auto& p : b.programs) EXPECT_EQ(countOf(p.fragmentSource, "oNormal ="), 0u) << p.name;
}

TEST(FramePlan, UnusedShaderIsNotCompiledAndTheReportSaysSo) {
  auto out = compilePaperConfig("education");
  for (const auto& p : out.bundle.programs) EXPECT_EQ(p.name.find("toon"), std::string::npos);
  bool said = false;
  for (const auto& s : out.plan.skipped) said = said || s.find("\"toon\"") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(FramePlan, HullPassOnlyWhenHullSizeIsPositive) {
  auto education = compilePaperConfig("education").bundle;
  const bundle::Pass* atomHull = findPass(education, "atom.hull");
  const bundle::Pass* connectorHull = findPass(education, "connector.hull");
  ASSERT_NE(atomHull, nullptr);
  ASSERT_NE(connectorHull, nullptr);
  EXPECT_EQ(connectorHull->cull, bundle::CullMode::Front);  // front faces culled
  auto future = compilePaperConfig("future").bundle;
  for (const auto& pass : future.passes) EXPECT_NE(pass.kind, bundle::PassKind::Hull) << pass.name;
}

// ["dof", "ssao"]: SSAO darkens the DoF result. The occlusion reads only depth and normals, so
// it runs before the compose, and the compose darkens its own result in the same pass.
TEST(FramePlan, PostEffectsRunInTheOrderListed) {
  auto b = compilePaperConfig("advertisement").bundle;
  auto names = passNames(b);
  auto at = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) - names.begin();
  };
  EXPECT_EQ(std::vector<std::string>(names.begin() + 4, names.end()),
            (std::vector<std::string>{"dof.separate", "dof.blur.h", "dof.blur.v", "ssao.occlusion",
                                      "ssao.blur", "dof.compose+ssao.apply"}));
  EXPECT_EQ(findPass(b, "ssao.apply"), nullptr);
  EXPECT_EQ(findPass(b, "dof.compose"), nullptr);
  const bundle::Pass* fused = findPass(b, "dof.compose+ssao.apply");
  ASSERT_NE(fused, nullptr);
  EXPECT_EQ(colorTargetsOf(b, *fused), (std::vector<std::string>{"output"}));
  std::set<std::string> read;
  for (const auto& in : fused->inputs) read.insert(b.targets.at(in.target).name);
  // The sharp colour is the scene's (DoF comes first), the AO the blurred buffer.
  EXPECT_TRUE(read.count("scene.color") && read.count("dof.far") && read.count("ssao.ao.h"))
      << ::testing::PrintToString(read);
  const bundle::Program* program = findProgram(b, "dof.compose+ssao.apply");
  ASSERT_NE(program, nullptr);
  EXPECT_EQ(countOf(program->fragmentSource, "texture(uAo"), 4u) << "the 4 vertical taps";
  EXPECT_LT(at("ssao.occlusion"), at("dof.compose+ssao.apply"));
}

// ["ssao", "dof"]: the DoF blurs the darkened colour; nothing is fused.
TEST(FramePlan, SsaoBeforeDofKeepsItsApplyPass) {
  auto out = compileText(singleShaderConfig(
      R"("shader": "basic")",
      R"(, {"name": "d", "shader": "dofPost"}, {"name": "ao", "shader": "ssaoPost"})",
      R"(["ao", "d"])"));
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  const bundle::Pass* apply = findPass(b, "ao.apply");
  const bundle::Pass* separate = findPass(b, "d.separate");
  const bundle::Pass* compose = findPass(b, "d.compose");
  ASSERT_TRUE(apply && separate && compose);
  EXPECT_EQ(colorTargetsOf(b, *compose), (std::vector<std::string>{"output"}));
  bool separateReadsSsao = false;
  for (const auto& in : separate->inputs)
    separateReadsSsao |= in.target == apply->colorTargets[0].target;
  EXPECT_TRUE(separateReadsSsao) << "the DoF must blur the SSAO result";
}

// Half-resolution SSAO: both blur directions at the AO buffer's size, the apply upsamples with
// one LINEAR fetch.
TEST(FramePlan, HalfResolutionSsaoBlursAtHalfResolution) {
  auto out = compileText(singleShaderConfig(
      R"("shader": "basic")",
      R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"resolution": "half"}})",
      R"(["ao"])"));
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  const auto names = passNames(b);
  EXPECT_EQ(std::vector<std::string>(names.begin() + 2, names.end()),
            (std::vector<std::string>{"ao.occlusion", "ao.blur", "ao.blur.v", "ao.apply"}));
  int halfTargets = 0;
  for (const auto& t : b.targets)
    if (t.name == "ao.ao" || t.name == "ao.ao.h" || t.name == "ao.ao.hv") {
      EXPECT_EQ(t.sizeDivisor, 2u) << t.name;
      ++halfTargets;
    }
  EXPECT_EQ(halfTargets, 3);
  const bundle::Pass* apply = findPass(b, "ao.apply");
  ASSERT_NE(apply, nullptr);
  bool readsHv = false;
  for (const auto& in : apply->inputs) readsHv |= b.targets.at(in.target).name == "ao.ao.hv";
  EXPECT_TRUE(readsHv);
  EXPECT_EQ(countOf(findProgram(b, "ao.apply")->fragmentSource, "texture(uAo"), 1u);
}

// The blur is depth- and normal-aware: with a blur the AO buffer and the horizontal pass's
// target are RGBA8 (AO, 16-bit depth, normal codes), read NEAREST (packed values do not
// filter), and the full-resolution apply tells the background from the packed depth, without
// uDepth. Without a blur the AO buffer stays R8, read LINEAR, and the apply reads uDepth.
TEST(FramePlan, SsaoBlurReadsPackedDepthNearest) {
  auto plan = [](const std::string& properties) {
    auto out = compileText(singleShaderConfig(
        R"("shader": "basic")",
        R"(, {"name": "ao", "shader": "ssaoPost", "properties": {)" + properties + "}}",
        R"(["ao"])"));
    EXPECT_TRUE(out.ok());
    return out.bundle;
  };
  auto format = [](const bundle::Bundle& b, const std::string& name) {
    for (const auto& t : b.targets)
      if (t.name == name) return t.format;
    ADD_FAILURE() << name;
    return bundle::TargetFormat::R8;
  };
  auto inputsOf = [](const bundle::Bundle& b, const std::string& pass) {
    std::map<std::string, bundle::Filter> filters;  // target name -> filter
    const bundle::Pass* p = findPass(b, pass);
    EXPECT_NE(p, nullptr) << pass;
    if (p)
      for (const auto& in : p->inputs) filters[b.targets.at(in.target).name] = in.state.filter;
    return filters;
  };
  const bundle::Bundle blurred = plan(R"("blur": 4)");
  EXPECT_EQ(format(blurred, "ao.ao"), bundle::TargetFormat::Rgba8);
  EXPECT_EQ(format(blurred, "ao.ao.h"), bundle::TargetFormat::Rgba8);
  EXPECT_EQ(inputsOf(blurred, "ao.blur"),
            (std::map<std::string, bundle::Filter>{{"ao.ao", bundle::Filter::Nearest}}));
  const auto apply = inputsOf(blurred, "ao.apply");
  EXPECT_EQ(apply.count("scene.depth"), 0u) << "the packed depth tells the background";
  ASSERT_EQ(apply.count("ao.ao.h"), 1u);
  EXPECT_EQ(apply.at("ao.ao.h"), bundle::Filter::Nearest);
  EXPECT_EQ(countOf(findProgram(blurred, "ao.apply")->fragmentSource, "texture(uDepth"), 0u);

  const bundle::Bundle half = plan(R"("blur": 4, "resolution": "half")");
  EXPECT_EQ(format(half, "ao.ao.hv"), bundle::TargetFormat::R8);
  EXPECT_EQ(inputsOf(half, "ao.apply").at("ao.ao.hv"), bundle::Filter::Linear);

  const bundle::Bundle sharp = plan(R"("blur": 0)");
  EXPECT_EQ(format(sharp, "ao.ao"), bundle::TargetFormat::R8);
  const auto sharpApply = inputsOf(sharp, "ao.apply");
  EXPECT_EQ(sharpApply.at("ao.ao"), bundle::Filter::Linear);
  EXPECT_EQ(sharpApply.count("scene.depth"), 1u);
}

TEST(FramePlan, NormalBufferOnlyWhenAPostEffectReadsIt) {
  auto ad = compilePaperConfig("advertisement").bundle;
  EXPECT_TRUE(hasTarget(ad, "scene.normal"));
  EXPECT_EQ(findPass(ad, "atom")->colorTargets.size(), 2u);
  EXPECT_EQ(countOf(findProgram(ad, "atom.advert")->fragmentSource, "oNormal ="), 1u);
  auto future = compilePaperConfig("future").bundle;  // DoF only: depth, no normals
  EXPECT_FALSE(hasTarget(future, "scene.normal"));
  EXPECT_TRUE(hasTarget(future, "scene.depth"));
  for (const auto& p : future.programs) EXPECT_EQ(countOf(p.fragmentSource, "oNormal ="), 0u);
}

TEST(FramePlan, ZeroWidthNearRangeHasNoNearLayer) {
  auto b = compilePaperConfig("future").bundle;  // layers [[0, 0, 0.7, 0.9]]
  for (const auto& t : b.targets) EXPECT_EQ(t.name.find("near"), std::string::npos) << t.name;
  for (const auto& p : b.programs) {
    EXPECT_EQ(countOf(p.fragmentSource, "sampler2D uNear;"), 0u) << p.name;
    EXPECT_EQ(countOf(p.fragmentSource, "oNear"), 0u) << p.name;
  }
  // With a near range, the near layer exists.
  auto withNear = compileText(singleShaderConfig(
      R"("shader": "basic")",
      R"(, {"name": "d", "shader": "dofPost", "properties": {"layers": [0.1, 0.2, 0.6, 0.8]}})",
      R"(["d"])"));
  EXPECT_TRUE(hasTarget(withNear.bundle, "d.near"));
  EXPECT_EQ(countOf(findProgram(withNear.bundle, "d.compose")->fragmentSource, "sampler2D uNear;"),
            1u);
  // Its complement is separated and blurred beside it (the compose shows it through the blurred
  // near layer's rim), in the shaders' output order: near, behind, far.
  const bundle::Pass* separate = findPass(withNear.bundle, "d.separate");
  ASSERT_NE(separate, nullptr);
  EXPECT_EQ(colorTargetsOf(withNear.bundle, *separate),
            (std::vector<std::string>{"d.near", "d.behind", "d.far"}));
  const bundle::Pass* blurH = findPass(withNear.bundle, "d.blur.h");
  ASSERT_NE(blurH, nullptr);
  EXPECT_EQ(colorTargetsOf(withNear.bundle, *blurH),
            (std::vector<std::string>{"d.near.h", "d.behind.h", "d.far.h"}));
  const bundle::Pass* compose = findPass(withNear.bundle, "d.compose");
  ASSERT_NE(compose, nullptr);
  const bundle::Program& program = withNear.bundle.programs.at(compose->program);
  std::map<std::string, std::string> composeReads;  // sampler -> target
  for (const auto& in : compose->inputs)
    composeReads[program.samplers.at(in.sampler).name] = withNear.bundle.targets.at(in.target).name;
  EXPECT_EQ(composeReads["uNear"], "d.near");
  EXPECT_EQ(composeReads["uBehind"], "d.behind");
  EXPECT_EQ(composeReads["uFar"], "d.far");
}

TEST(FramePlan, DofWithEverythingInFocusIsSkipped) {
  auto out = compileText(singleShaderConfig(
      R"("shader": "basic")",
      R"(, {"name": "d", "shader": "dofPost", "properties": {"layers": [0, 0, 1, 1]}})",
      R"(["d"])"));
  EXPECT_EQ(findPass(out.bundle, "d.separate"), nullptr);
  // The identity effect is nothing at all: the surfaces draw straight into the output.
  EXPECT_EQ(out.bundle.passes.size(), 2u);
  for (const auto& pass : out.bundle.passes)
    EXPECT_EQ(colorTargetsOf(out.bundle, pass), (std::vector<std::string>{"output"}));
  EXPECT_FALSE(hasTarget(out.bundle, "scene.color"));
}

TEST(FramePlan, ShadowMapsOnlyForShadowCastingLights) {
  auto future = compilePaperConfig("future").bundle;  // light 0 casts a hard shadow
  EXPECT_TRUE(hasTarget(future, "shadow0"));
  EXPECT_FALSE(hasTarget(future, "shadow1"));
  EXPECT_EQ(findPass(future, "shadow0.atom")->lightSlot, 0);
  auto education = compilePaperConfig("education").bundle;
  for (const auto& p : education.programs) EXPECT_EQ(countOf(p.fragmentSource, "uShadowMap"), 0u);
}

// A JCF with a basic surface and the given lights (a JSON array's elements).
std::string withLights(const std::string& lights) {
  return R"({"mapping": {"atom": "s", "connector": "s"}, "shaders": [{"name": "s", )"
         R"("shader": "basic"}], "lights": [)" +
         lights + "]}";
}

const bundle::Target* targetNamed(const bundle::Bundle& b, const std::string& name) {
  for (const auto& t : b.targets)
    if (t.name == name) return &t;
  return nullptr;
}

// Each light's map is as large as its "shadow_map" says (when it says nothing, 2048 for a hard
// shadow, 1024 for a soft one): the bundle's fixedSize is all the runtime reads to allocate it.
TEST(FramePlan, ShadowTargetTakesItsLightsMapSize) {
  auto b = compileText(withLights(R"({"type": "directional", "position": [1, 1, 1],
      "shadow": "hard"}, {"type": "directional", "position": [-1, 1, 1], "shadow": "soft",
      "shadow_map": 256}, {"type": "point", "position": [2, 2, 2], "shadow": "hard",
      "shadow_map": 512}, {"type": "directional", "position": [0, 1, 1], "shadow": "soft"})"))
               .bundle;
  ASSERT_NE(targetNamed(b, "shadow0"), nullptr);
  EXPECT_EQ(targetNamed(b, "shadow0")->fixedSize, 2048u);
  ASSERT_NE(targetNamed(b, "shadow1"), nullptr);
  EXPECT_EQ(targetNamed(b, "shadow1")->fixedSize, 256u);
  ASSERT_NE(targetNamed(b, "shadow2"), nullptr);
  EXPECT_EQ(targetNamed(b, "shadow2")->fixedSize, 512u);
  ASSERT_NE(targetNamed(b, "shadow3"), nullptr);
  EXPECT_EQ(targetNamed(b, "shadow3")->fixedSize, 1024u);
  EXPECT_EQ(bundle::validateBundle(b), "");
}

// The soft filter's taps are "shadow_taps" bilinear comparisons (4 by default), unrolled into
// the variant; a hard shadow is one.
TEST(FramePlan, SoftShadowUnrollsItsTaps) {
  auto lookups = [](const std::string& light) {
    auto b = compileText(withLights(light)).bundle;
    const bundle::Program* atom = findProgram(b, "atom.s");
    return atom ? countOf(atom->fragmentSource, "texture(uShadowMap0") : 0u;
  };
  EXPECT_EQ(lookups(R"({"type": "directional", "position": [1, 1, 1], "shadow": "hard"})"), 1u);
  EXPECT_EQ(lookups(R"({"type": "directional", "position": [1, 1, 1], "shadow": "soft"})"), 4u);
  EXPECT_EQ(lookups(R"({"type": "directional", "position": [1, 1, 1], "shadow": "soft",
      "shadow_taps": 3, "shadow_map": 2048})"),
            3u);
}

// The soft disc's radius is a width at the molecule: in texels it grows with the map.
TEST(FramePlan, SoftRadiusInTexelsFollowsTheMapSize) {
  auto constants = [](int mapSize) {
    LoadResult r = loadConfigText(
        withLights(R"({"type": "directional", "position": [1, 1, 1], "shadow": "soft",
          "shadow_map": )" +
                   std::to_string(mapSize) + "}"),
        "t.json");
    EXPECT_TRUE(r.config) << formatText(r.diagnostics);
    return plan::surfaceConstants(*r.config, "atom", r.config->shaders[0],
                                  plan::SurfacePassMode::Colour, false, false);
  };
  auto value = [](const variants::Constants& c, const std::string& name) {
    return std::get<float>(c.at(name));
  };
  auto at512 = constants(512), at2048 = constants(2048);
  EXPECT_FLOAT_EQ(value(at512, "L0_SHADOW_TEXEL"), 1.0f / 512);
  EXPECT_FLOAT_EQ(value(at2048, "L0_SHADOW_TEXEL"), 1.0f / 2048);
  EXPECT_FLOAT_EQ(value(at2048, "L0_SHADOW_RADIUS"), 4 * value(at512, "L0_SHADOW_RADIUS"));
  EXPECT_FLOAT_EQ(value(at512, "L0_SHADOW_RADIUS") * value(at512, "L0_SHADOW_TEXEL"),
                  value(at2048, "L0_SHADOW_RADIUS") * value(at2048, "L0_SHADOW_TEXEL"));
  EXPECT_EQ(std::get<std::int32_t>(at512.at("L0_SHADOW_TAPS")), kDefaultShadowTaps);
}

TEST(FramePlan, IdenticalVariantsAreStoredOnce) {
  auto out = compileText(singleShaderConfig(
      R"("shader": "basic")",
      R"(, {"name": "ao1", "shader": "ssaoPost"}, {"name": "ao2", "shader": "ssaoPost"})",
      R"(["ao1", "ao2"])"));
  ASSERT_TRUE(out.ok());
  EXPECT_NE(findProgram(out.bundle, "ao1.occlusion"), nullptr);
  EXPECT_EQ(findProgram(out.bundle, "ao2.occlusion"), nullptr);
  EXPECT_EQ(programOf(out.bundle, *findPass(out.bundle, "ao2.occlusion")), "ao1.occlusion");
  EXPECT_EQ(bundle::validateBundle(out.bundle), "");
}

TEST(FramePlan, MovableLightsStayUniformsBakedLightsDoNot) {
  auto b = compilePaperConfig("future").bundle;  // light 0 baked, light 1 movable
  const bundle::Program* atom = findProgram(b, "atom.future");
  ASSERT_NE(atom, nullptr);
  auto hasUniform = [&](const std::string& n) {
    for (const auto& u : atom->uniforms)
      if (u.name == n) return true;
    return false;
  };
  EXPECT_TRUE(hasUniform("uLight1Position"));
  EXPECT_TRUE(hasUniform("uLight1Color"));
  EXPECT_FALSE(hasUniform("uLight0Position"));
  EXPECT_FALSE(hasUniform("uLight0Color"));
  ASSERT_EQ(b.lights.size(), 2u);  // the movable one and the shadow caster
}

}  // namespace
}  // namespace jcf::testing
