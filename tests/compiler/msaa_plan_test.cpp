// MSAA in the plan: the camera's "msaa" gives multisampled draw targets, alpha-to-coverage
// surface and hull draws, and one resolve pass into exactly what is read next.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "compile_test_support.h"
#include "jcf/bundle/executable.h"

namespace jcf::testing {
namespace {

std::string paperText(const std::string& name) {
  std::ifstream in(configPath(name));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The paper config with "msaa": samples added to its camera.
pipeline::CompileOutput paperWithMsaa(const std::string& name, int samples) {
  std::string text = paperText(name);
  const std::string camera = "\"camera\": {";
  text.insert(text.find(camera) + camera.size(), " \"msaa\": " + std::to_string(samples) + ",");
  return compileText(text, name + ".json");
}

const bundle::Target* target(const bundle::Bundle& b, const std::string& name) {
  for (const auto& t : b.targets)
    if (t.name == name) return &t;
  return nullptr;
}

std::vector<std::string> resolvesOf(const bundle::Bundle& b, const bundle::Pass& pass) {
  std::vector<std::string> out;
  for (const auto& r : pass.resolves)
    out.push_back(b.targets[r.source].name + "->" + b.targets[r.destination].name +
                  (r.opaque ? " opaque" : ""));
  return out;
}

TEST(MsaaPlan, WithoutTheKeyNothingIsMultisampled) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    auto b = compilePaperConfig(name).bundle;
    for (const auto& t : b.targets) EXPECT_EQ(t.samples, 1u) << name << " " << t.name;
    for (const auto& p : b.passes) {
      EXPECT_NE(p.kind, bundle::PassKind::Resolve) << name;
      EXPECT_FALSE(p.alphaToCoverage) << name << " " << p.name;
    }
    for (const auto& p : b.programs)
      EXPECT_EQ(countOf(p.fragmentSource, "dFdx"), 0u) << name << " " << p.name;
  }
}

TEST(MsaaPlan, WithoutPostEffectsTheSurfacesResolveStraightIntoTheOutput) {
  auto out = paperWithMsaa("scientific", 4);
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  EXPECT_EQ(bundle::checkExecutable(b), "");
  ASSERT_NE(target(b, "msaa.color"), nullptr);
  EXPECT_EQ(target(b, "msaa.color")->samples, 4u);
  EXPECT_EQ(target(b, "msaa.depth")->samples, 4u);
  EXPECT_FALSE(hasTarget(b, "output.depth"));  // the multisampled depth replaces it
  for (const char* name : {"atom", "connector"}) {
    const bundle::Pass* p = findPass(b, name);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(p->alphaToCoverage);
    EXPECT_EQ(colorTargetsOf(b, *p), (std::vector<std::string>{"msaa.color"}));
  }
  const bundle::Pass* resolve = findPass(b, "msaa.resolve");
  ASSERT_NE(resolve, nullptr);
  EXPECT_EQ(resolve, &b.passes.back());
  EXPECT_EQ(resolvesOf(b, *resolve), (std::vector<std::string>{"msaa.color->output opaque"}));
  // The coverage code is in the colour programs (derivatives of the discriminant) only.
  EXPECT_GT(countOf(findProgram(b, "atom.science")->fragmentSource, "dFdx"), 0u);
}

TEST(MsaaPlan, PostEffectsReadResolvedColourNormalAndDepth) {
  auto out = paperWithMsaa("advertisement", 2);
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  EXPECT_EQ(bundle::checkExecutable(b), "");
  const bundle::Pass* resolve = findPass(b, "msaa.resolve");
  ASSERT_NE(resolve, nullptr);
  EXPECT_EQ(resolvesOf(b, *resolve),
            (std::vector<std::string>{"msaa.color->scene.color opaque", "msaa.normal->scene.normal",
                                      "msaa.depth->scene.depth"}));
  // Resolved before the first post pass reads; shadow maps stay single-sampled.
  std::size_t resolveAt = static_cast<std::size_t>(resolve - b.passes.data());
  for (std::size_t i = 0; i < b.passes.size(); ++i) {
    if (b.passes[i].kind == bundle::PassKind::Fullscreen) {
      EXPECT_GT(i, resolveAt);
    }
    if (b.passes[i].kind == bundle::PassKind::Surface) {
      EXPECT_LT(i, resolveAt);
    }
  }
  EXPECT_EQ(target(b, "shadow0")->samples, 1u);
  EXPECT_FALSE(findPass(b, "shadow0.atom")->alphaToCoverage);
}

TEST(MsaaPlan, OnlyWhatIsReadIsResolved) {
  // Education: toon with hulls, no post effects that read normals or depth.
  auto out = paperWithMsaa("education", 4);
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  EXPECT_EQ(bundle::checkExecutable(b), "");
  EXPECT_TRUE(findPass(b, "atom.hull")->alphaToCoverage);
  EXPECT_FALSE(hasTarget(b, "msaa.normal"));
  const bundle::Pass* resolve = findPass(b, "msaa.resolve");
  ASSERT_NE(resolve, nullptr);
  for (const auto& r : resolve->resolves)
    EXPECT_NE(b.targets[r.destination].format, bundle::TargetFormat::Depth24)
        << "depth resolved though no post effect reads it";
}

}  // namespace
}  // namespace jcf::testing
