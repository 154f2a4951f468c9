// The paper configs against the profiles; a deliberately heavy config against low-end.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "jcf/budget/profile.h"
#include "jcf/budget/verdict.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"

namespace jcf::budget {
namespace {

std::string sourceDir() { return JCF_SOURCE_DIR; }

Profile profileNamed(const std::string& name) {
  ProfileResult r = loadProfile(sourceDir() + "/configs/budgets/" + name + ".json");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error());
  return r.ok() ? r.profile() : Profile{};
}

pipeline::CompileOutput compileText(const std::string& text, const std::string& name) {
  LoadResult loaded = loadConfigText(text, name);
  EXPECT_TRUE(loaded.config.has_value()) << name;
  if (!loaded.config) return {};
  pipeline::CompileOutput out = pipeline::compileConfig(*loaded.config, text, name);
  EXPECT_TRUE(out.ok()) << spirv::formatDiagnostics(out.diagnostics);
  return out;
}

pipeline::CompileOutput compilePaper(const std::string& name) {
  std::ifstream in(sourceDir() + "/configs/" + name + ".json", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return compileText(s.str(), name + ".json");
}

std::map<std::string, ProgramCost> costAll(const pipeline::CompileOutput& out) {
  std::map<std::string, ProgramCost> costs;
  for (const auto& p : out.programs) {
    std::string vs, fs;
    for (const auto& bp : out.bundle.programs)
      if (bp.name == p.name) {
        vs = bp.vertexSource;
        fs = bp.fragmentSource;
      }
    ProgramCost c = analyzeProgram(p.name, p.vertexSpirv, p.fragmentSpirv, vs, fs);
    costs[p.name] = c;
    for (const auto& a : p.aliases) costs[a] = c;
  }
  return costs;
}

struct Report {
  std::vector<Verdict> programs;
  FrameCost frame;
  Verdict frameVerdict;
  bool pass() const {
    for (const auto& v : programs)
      if (!v.pass()) return false;
    return frameVerdict.pass();
  }
  std::vector<std::string> exceeded() const {
    std::vector<std::string> out = frameVerdict.exceeded();
    for (const auto& v : programs)
      for (const auto& e : v.exceeded()) out.push_back(v.subject + ": " + e);
    return out;
  }
};

Report check(const std::string& name, const pipeline::CompileOutput& out, const Profile& profile) {
  Report r;
  const auto costs = costAll(out);
  std::printf("== %s against %s\n", name.c_str(), profile.name.c_str());
  for (const auto& p : out.programs) {
    const ProgramCost& c = costs.at(p.name);
    const auto& fs = c.fragment;
    std::printf(
        "  %-28s fs: fma %6.0f cvt %4.0f sfu %4.0f tex %4.0f ls %3.0f  cycles %7.2f (%s)  "
        "vs cycles %5.2f  br %u loops %u  mediump %.0f%%\n",
        p.name.c_str(), fs.longestPath ? fs.longestPath->fma : -1.0,
        fs.longestPath ? fs.longestPath->cvt : -1.0, fs.longestPath ? fs.longestPath->sfu : -1.0,
        fs.longestPath ? fs.longestPath->texture : -1.0,
        fs.longestPath ? fs.longestPath->loadStore : -1.0,
        fs.longestPath ? cycles(*fs.longestPath, profile.throughput) : -1.0,
        fs.longestPath ? boundPipe(*fs.longestPath, profile.throughput).c_str() : "unbounded",
        c.vertex.longestPath ? cycles(*c.vertex.longestPath, profile.throughput) : -1.0,
        fs.branches, fs.loops, 100 * fs.mediumpShare());
    r.programs.push_back(checkProgram(c, profile));
  }
  r.frame = frameCost(out.bundle, costs, profile);
  for (const auto& row : r.frame.rows)
    std::printf("    pass %-24s x%.3f  %7.2f cycles/px  %6.2f samples/px\n", row.pass.c_str(),
                row.scale, row.cyclesPerPixel, row.samplesPerPixel);
  r.frameVerdict = checkFrame(name, r.frame, profile);
  std::printf("%s", r.frameVerdict.text().c_str());
  for (const auto& v : r.programs)
    if (!v.pass() || !v.warnings.empty()) std::printf("%s", v.text().c_str());
  return r;
}

class PaperConfig : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperConfig, FitsMidRange) {
  const auto out = compilePaper(GetParam());
  ASSERT_FALSE(out.programs.empty());
  const Report r = check(GetParam(), out, profileNamed("mid-range"));
  EXPECT_TRUE(r.pass()) << ::testing::PrintToString(r.exceeded());
  EXPECT_TRUE(r.frame.missingPrograms.empty());
  EXPECT_GT(r.frame.cyclesPerPixel, 0.0);
}

TEST_P(PaperConfig, FitsEs3Minimum) {
  const auto out = compilePaper(GetParam());
  const Report r = check(GetParam(), out, profileNamed("es3-minimum"));
  EXPECT_TRUE(r.pass()) << ::testing::PrintToString(r.exceeded());
}

INSTANTIATE_TEST_SUITE_P(Budget, PaperConfig,
                         ::testing::Values("advertisement", "education", "scientific", "future"));

// SSAO with 256 samples and soft shadows from 4 lights: must not fit a low-end phone.
const char* kHeavy = R"({
  "camera": {"orthographic": false},
  "mapping": {"atom": "s", "connector": "s", "post_effects": ["dof", "ssao"]},
  "shaders": [
    {"name": "s", "shader": "basic", "properties": {"smoothness": 0.6, "metallic": 0.1}},
    {"name": "dof", "shader": "dofPost", "properties": {"layers": [[0, 0.1, 0.7, 0.9]]}},
    {"name": "ssao", "shader": "ssaoPost", "properties": {"samples": 256, "blur": 4}}
  ],
  "lights": [
    {"type": "directional", "position": [1, 1, 1], "shadow": "soft"},
    {"type": "directional", "position": [-1, 1, 1], "shadow": "soft"},
    {"type": "directional", "position": [1, -1, 1], "shadow": "soft"},
    {"type": "directional", "position": [0, 0, 1], "shadow": "soft"}
  ]
})";

TEST(BudgetHeavy, SsaoWith256SamplesAndFourSoftShadowsExceedsLowEnd) {
  const auto out = compileText(kHeavy, "heavy.json");
  ASSERT_FALSE(out.programs.empty());
  const Report r = check("heavy", out, profileNamed("low-end"));
  EXPECT_FALSE(r.pass());
  const auto over = r.exceeded();
  ASSERT_FALSE(over.empty());
  bool namesCycles = false;
  for (const auto& e : over) namesCycles = namesCycles || e.find("cycles") != std::string::npos;
  EXPECT_TRUE(namesCycles) << ::testing::PrintToString(over);
  std::printf("heavy exceeds low-end: %s\n", ::testing::PrintToString(over).c_str());
}

// The shadow's knobs are priced: each soft tap is one texture sample per shaded fragment, and
// the map pass costs its shadow_map^2 fragments (docs/budget.md "Shadow").
TEST(BudgetShadow, TapsAreTextureSamplesAndTheMapPassItsSize) {
  auto frameOf = [](int mapSize, int taps) {
    const std::string text =
        R"({"mapping": {"atom": "s", "connector": "s"}, "shaders": [{"name": "s",
        "shader": "basic"}], "lights": [{"type": "directional", "position": [1, 1, 1],
        "shadow": "soft", "shadow_map": )" +
        std::to_string(mapSize) + R"(, "shadow_taps": )" + std::to_string(taps) + "}]}";
    const auto out = compileText(text, "shadow.json");
    return frameCost(out.bundle, costAll(out), profileNamed("mid-range"));
  };
  const Profile mid = profileNamed("mid-range");
  const FrameCost few = frameOf(512, 2), many = frameOf(2048, 10);
  // Two surface passes (atoms, connectors) at the profile's overdraw: 8 taps more each.
  EXPECT_DOUBLE_EQ(many.samplesPerPixel - few.samplesPerPixel, 8 * 2 * mid.frame.surfaceOverdraw);
  const double outputPixels =
      static_cast<double>(mid.frame.referenceWidth) * mid.frame.referenceHeight;
  for (const auto& [frame, size] : {std::pair{&few, 512.0}, std::pair{&many, 2048.0}})
    for (const auto& row : frame->rows)
      if (row.kind == bundle::PassKind::Shadow) {
        EXPECT_DOUBLE_EQ(row.scale, size * size / outputPixels * mid.frame.surfaceOverdraw)
            << row.pass;
      }
  EXPECT_GT(many.cyclesPerPixel, few.cyclesPerPixel);
}

TEST(BudgetProfiles, AllProfilesLoad) {
  for (const char* n : {"low-end", "mid-range", "es3-minimum"}) {
    const Profile p = profileNamed(n);
    EXPECT_EQ(p.name, n);
    EXPECT_GT(p.stage.fragmentCycles, 0.0);
  }
}

TEST(BudgetProfiles, ClearErrors) {
  EXPECT_EQ(loadProfile("/nonexistent/p.json").error(),
            "/nonexistent/p.json: cannot open: No such file or directory");
  EXPECT_EQ(parseProfile("{", "p").error(), "p: not valid JSON");
  const ProfileResult r = parseProfile(
      R"({"name": "x", "gpuClass": "y", "throughput": {"fma": "fast"}, "stage": {}, "frame": {},
         "typo": 1})",
      "p.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("'throughput.fma' must be a number, got string"), std::string::npos);
  EXPECT_NE(r.error().find("missing 'stage.fragmentCycles'"), std::string::npos);
  EXPECT_NE(r.error().find("unknown key 'typo'"), std::string::npos);
}

}  // namespace
}  // namespace jcf::budget
