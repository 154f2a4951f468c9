// The property over the whole JCF schema on a real GLES context (Mesa llvmpipe): every
// generated config compiles, round-trips through the bundle codec, builds a renderer, draws
// ethanol without an error and without a non-finite pixel. Failures print the seed, the stage
// and its message, and the first failure of each kind shrunk to a minimal JCF.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "jcf/validate.h"
#include "pipeline/compile_config.h"
#include "property_run.h"
#include "property_scene.h"
#include "with_context.h"

namespace jcf::property {
namespace {

// JCF_PROPERTY_CONFIGS / JCF_PROPERTY_SEED in the environment override the built-in count
// (the CMake define: fewer under sanitizers) and the first seed.
std::uint64_t fromEnvironment(const char* name, std::uint64_t fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::strtoull(value, nullptr, 10) : fallback;
}

class Property : public gles::test::WithGlesContext<> {};

TEST_F(Property, EveryGeneratedJcfCompilesLoadsAndRendersFinite) {
  RunOptions options;
  options.firstSeed = fromEnvironment("JCF_PROPERTY_SEED", 1);
  options.count = static_cast<int>(fromEnvironment("JCF_PROPERTY_CONFIGS", JCF_PROPERTY_CONFIGS));
  // Two failure kinds shrunk within a bounded number of checks keep a failing run short; the
  // soak command shrinks more.
  options.maxShrunk = 2;
  options.maxShrinkEvaluations = 200;
  RunTally tally = runProperty(options);
  ASSERT_EQ(tally.tried, options.count);
  for (const Failure& f : tally.failures) {
    if (f.stage == Stage::Validate)
      ADD_FAILURE() << "generator bug: seed " << f.seed << " made a JCF the validator rejects:\n"
                    << f.message << f.config.dump(2);
    else
      ADD_FAILURE() << describeFailure(f) << "\nreproduce: JCF_PROPERTY_SEED=" << f.seed
                    << " JCF_PROPERTY_CONFIGS=1";
  }
  std::cout << tally.passed << " of " << tally.tried << " configs hold the property ("
            << tally.checkSeconds / std::max(tally.tried, 1) << " s per config; shrinking "
            << tally.shrinkSeconds << " s)\n";
  for (const auto& [stage, count] : tally.failuresByStage)
    std::cout << "  " << count << " failed at " << stage << "\n";
}

nlohmann::json paperConfig(const std::string& name) {
  std::ifstream in(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json");
  return nlohmann::json::parse(in);
}

// The check accepts what works: the paper's four styles hold the property.
TEST_F(Property, ThePaperConfigsHoldIt) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    CheckOutcome outcome = checkJcf(paperConfig(name), ethanolScene());
    EXPECT_TRUE(outcome.passed()) << name << " fails at " << stageName(outcome.stage) << ": "
                                  << outcome.message;
  }
}

// The render stages can fail: a NaN written by a surface program and a program the driver
// rejects are each caught at their stage.
TEST_F(Property, TheRenderStagesCatchBrokenPrograms) {
  std::string text = paperConfig("scientific").dump();
  LoadResult loaded = loadConfigText(text, "scientific.json");
  ASSERT_TRUE(loaded.config);
  pipeline::CompileOutput compiled = pipeline::compileConfig(*loaded.config, text, "s.json");
  ASSERT_TRUE(compiled.ok());
  ASSERT_TRUE(checkRendering(compiled.bundle, ethanolScene()).passed());

  bundle::Bundle nan = compiled.bundle, rejected = compiled.bundle;
  for (auto& p : nan.programs) {
    std::size_t at = p.fragmentSource.find("oColor = ");
    ASSERT_NE(at, std::string::npos) << p.name;
    p.fragmentSource.insert(at + 9, "vec4(sqrt(-1.0 - gl_FragCoord.x)) + ");
  }
  CheckOutcome nanOutcome = checkRendering(nan, ethanolScene());
  EXPECT_EQ(nanOutcome.stage, Stage::NonFinite) << nanOutcome.message;

  rejected.programs.front().fragmentSource += "\nthis is not ESSL\n";
  CheckOutcome rejectedOutcome = checkRendering(rejected, ethanolScene());
  EXPECT_EQ(rejectedOutcome.stage, Stage::CreateRenderer) << rejectedOutcome.message;
}

}  // namespace
}  // namespace jcf::property
