// MSAA in the plan: the camera's "msaa" gives multisampled draw targets, alpha-to-coverage
// surface and hull draws, and one resolve pass into exactly what is read next.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "compile_test_support.h"
#include "jcf/budget/profile.h"
#include "jcf/bundle/executable.h"
#include "jcf/validate.h"
#include "report/msaa_choice.h"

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
    out.push_back(b.targets[r.source].name + "->" + b.targets[r.destination].name + "");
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

// Without post effects the surfaces draw light into sRGB storage, the resolve averages it into
// scene.color, and the present pass encodes it into the output (RGBA8, display values).
TEST(MsaaPlan, WithoutPostEffectsTheResolveAveragesLightAndThePresentEncodes) {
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
  EXPECT_EQ(target(b, "msaa.color")->format, bundle::TargetFormat::Srgba8);
  EXPECT_EQ(target(b, "scene.color")->format, bundle::TargetFormat::Srgba8);
  EXPECT_EQ(target(b, "output")->format, bundle::TargetFormat::Rgba8);
  const bundle::Pass* resolve = findPass(b, "msaa.resolve");
  ASSERT_NE(resolve, nullptr);
  EXPECT_EQ(resolvesOf(b, *resolve), (std::vector<std::string>{"msaa.color->scene.color"}));
  const bundle::Pass* present = findPass(b, "present");
  ASSERT_NE(present, nullptr);
  EXPECT_EQ(present, &b.passes.back());
  EXPECT_EQ(colorTargetsOf(b, *present), (std::vector<std::string>{"output"}));
  // The surfaces leave the encoding to the storage (no polynomial), the present pass encodes.
  EXPECT_EQ(countOf(findProgram(b, "atom.science")->fragmentSource, "0.0788557"), 0u);
  EXPECT_GT(countOf(findProgram(b, "present")->fragmentSource, "0.0788557"), 0u);
  // The coverage code is in the colour programs (derivatives of the discriminant) only.
  EXPECT_GT(countOf(findProgram(b, "atom.science")->fragmentSource, "dFdx"), 0u);
}

// Single-sampled without post effects nothing is stored in between: the surfaces encode into
// the output themselves.
TEST(MsaaPlan, SingleSampledWithoutPostEffectsTheSurfacesEncodeIntoTheOutput) {
  auto out = paperWithMsaa("scientific", 1);
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  EXPECT_FALSE(hasTarget(b, "scene.color"));
  EXPECT_EQ(findPass(b, "present"), nullptr);
  EXPECT_GT(countOf(findProgram(b, "atom.science")->fragmentSource, "0.0788557"), 0u);
}

// Under MSAA the post effects read the single-sampled depth and normals of the geometry
// prepass, and only the colour is resolved: no multisampled normal buffer, and the
// multisampled depth is discarded where the surfaces' render pass ends.
TEST(MsaaPlan, PostEffectsReadPrepassDepthAndNormalsAndResolvedColour) {
  auto out = paperWithMsaa("advertisement", 2);
  ASSERT_TRUE(out.ok());
  const auto& b = out.bundle;
  EXPECT_EQ(bundle::checkExecutable(b), "");
  const bundle::Pass* resolve = findPass(b, "msaa.resolve");
  ASSERT_NE(resolve, nullptr);
  EXPECT_EQ(resolvesOf(b, *resolve), (std::vector<std::string>{"msaa.color->scene.color"}));
  EXPECT_FALSE(hasTarget(b, "msaa.normal"));
  const bundle::Pass* geometry = findPass(b, "atom.geometry");
  ASSERT_NE(geometry, nullptr);
  ASSERT_EQ(geometry->colorTargets.size(), 1u);
  EXPECT_EQ(b.targets[geometry->colorTargets[0].target].name, "scene.normal");
  EXPECT_EQ(b.targets[geometry->depthTarget].name, "scene.depth");
  EXPECT_FALSE(geometry->alphaToCoverage);
  const auto msaaDepth = static_cast<std::uint32_t>(target(b, "msaa.depth") - b.targets.data());
  for (const auto& group : b.renderPasses) {
    if (b.passes[group.firstPass].name == "atom") {
      EXPECT_EQ(group.invalidate, (std::vector<std::uint32_t>{msaaDepth}));
    }
  }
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
    EXPECT_FALSE(bundle::isDepth(b.targets[r.destination].format))
        << "depth resolved though no post effect reads it";
}

TEST(MsaaPlan, CheckExecutableRefusesWhatEs3CannotDo) {
  const bundle::Bundle good = paperWithMsaa("future", 4).bundle;
  ASSERT_EQ(bundle::checkExecutable(good), "");
  auto index = [&](const std::string& name) {
    for (std::uint32_t i = 0; i < good.targets.size(); ++i)
      if (good.targets[i].name == name) return i;
    return bundle::kNoIndex;
  };
  auto expectRefused = [&](const std::function<void(bundle::Bundle&)>& change,
                           const std::string& message) {
    bundle::Bundle b = good;
    change(b);
    EXPECT_NE(bundle::checkExecutable(b).find(message), std::string::npos)
        << "got: " << bundle::checkExecutable(b);
  };
  expectRefused([&](bundle::Bundle& b) { b.targets[index("msaa.color")].samples = 8; },
                "8 samples, ES 3.0 guarantees 4");
  expectRefused(
      [&](bundle::Bundle& b) {
        for (auto& p : b.passes)
          for (auto& in : p.inputs)
            if (in.target == index("scene.color")) in.target = index("msaa.color");
      },
      "a multisampled target cannot be sampled: resolve it");
  expectRefused([&](bundle::Bundle& b) { b.targets[index("msaa.depth")].samples = 2; },
                "differ in samples per pixel");
  expectRefused(
      [&](bundle::Bundle& b) {
        for (auto& p : b.passes)
          for (auto& r : p.resolves) r.destination = index("scene.depth");
      },
      "formats differ");
  expectRefused([&](bundle::Bundle& b) { b.targets[index("scene.color")].samples = 4; },
                "the destination must have one sample");
  expectRefused(
      [&](bundle::Bundle& b) {
        for (auto& t : b.targets) t.samples = 1;
      },
      "alpha to coverage needs multisampled attachments");
}

// Unset, the profile's 4 samples as far as the frame fits; a JCF's own count stands. Scientific
// reads no texture but its resolve's (4 samples per pixel at 4x, 2 at 2x): a profile allowing 3
// samples per pixel gets 2x, one allowing 1 gets 1x, and each says why.
TEST(MsaaPlan, TheProfileDefaultYieldsToTheFrameBudget) {
  std::ifstream in(std::string(JCF_SOURCE_DIR) + "/configs/budgets/mid-range.json");
  std::stringstream text;
  text << in.rdbuf();
  auto withSampleBudget = [&](int samples) {
    std::string p = text.str();
    const std::string key = "\"textureSamplesPerPixel\": 64";
    p.replace(p.find(key), key.size(), "\"textureSamplesPerPixel\": " + std::to_string(samples));
    budget::ProfileResult r = budget::parseProfile(p);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.profile();
  };
  variants::ProgramBuilder builder;
  report::CostMemo costs;
  auto choose = [&](const std::string& jcf, const budget::Profile& profile) {
    LoadResult loaded = loadConfigText(jcf, "t.json");
    EXPECT_TRUE(loaded.config.has_value());
    return report::compileWithDefaultMsaa(*loaded.config, jcf, "t.json", profile, builder, costs,
                                          1);
  };
  const std::string scientific = paperText("scientific");
  const report::MsaaChoice roomy = choose(scientific, withSampleBudget(64));
  EXPECT_EQ(roomy.samples, 4);
  EXPECT_EQ(roomy.note, "");
  const report::MsaaChoice tight = choose(scientific, withSampleBudget(3));
  EXPECT_EQ(tight.samples, 2);
  EXPECT_NE(tight.note.find("would put the frame over budget"), std::string::npos) << tight.note;
  EXPECT_EQ(choose(scientific, withSampleBudget(1)).samples, 1);
  std::string forced = scientific;
  forced.insert(forced.find("\"camera\": {") + 11, " \"msaa\": 4,");
  EXPECT_EQ(choose(forced, withSampleBudget(1)).samples, 4);
}

TEST(MsaaPlan, ProfilesTakeOneTwoOrFourSamples) {
  const std::string base = R"({"name": "p", "gpuClass": "x",
    "throughput": {"fma": 1, "cvt": 1, "sfu": 1, "texture": 1, "loadStore": 1},
    "stage": {"fragmentCycles": 1, "vertexCycles": 1, "vertexUniformVectors": 1,
              "fragmentUniformVectors": 1, "varyingVectors": 1, "samplers": 1, "drawBuffers": 1,
              "uniformBlockSize": 1},
    "device": {"cores": 1, "clockMHz": 1, "bandwidthGBps": 1, "bandwidthSource": "a test"},
    "frame": {"fragmentCyclesPerPixel": 1, "textureSamplesPerPixel": 1, "referenceWidth": 1,
              "referenceHeight": 1, "surfaceOverdraw": 1)";
  EXPECT_EQ(budget::parseProfile(base + "}}").profile().frame.msaa, 1u);
  EXPECT_EQ(budget::parseProfile(base + R"(, "msaa": 2}})").profile().frame.msaa, 2u);
  budget::ProfileResult three = budget::parseProfile(base + R"(, "msaa": 3}})");
  ASSERT_FALSE(three.ok());
  EXPECT_NE(three.error().find("'frame.msaa' must be 1, 2 or 4"), std::string::npos);
}

}  // namespace
}  // namespace jcf::testing
