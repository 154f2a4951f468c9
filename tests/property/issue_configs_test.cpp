// The configs the contract issue found refused by the runtime after `jcfc check` accepted them
// now hold the whole property: compile, read back, build a renderer, draw finite pixels.
#include <gtest/gtest.h>

#include "property_check.h"
#include "property_scene.h"
#include "with_context.h"

namespace jcf::property {
namespace {

nlohmann::json withLight(const nlohmann::json& shader, const nlohmann::json& light,
                         const nlohmann::json& post = nlohmann::json::array(),
                         const nlohmann::json& extra = nlohmann::json::array()) {
  nlohmann::json shaders = nlohmann::json::array({shader});
  for (const auto& e : extra) shaders.push_back(e);
  return {{"mapping", {{"atom", "s"}, {"connector", "s"}, {"post_effects", post}}},
          {"shaders", shaders},
          {"lights", nlohmann::json::array({light})}};
}

class IssueConfigs : public gles::test::WithGlesContext<> {};

TEST_F(IssueConfigs, AShadowOfStrengthZeroRenders) {
  for (const char* kind : {"basic", "toon"})
    for (bool movable : {false, true})
      for (const char* shadow : {"hard", "soft"}) {
        auto config = withLight({{"name", "s"}, {"shader", kind}}, {{"type", "directional"},
                                                                    {"position", {1, 1, 1}},
                                                                    {"shadow", shadow},
                                                                    {"strength", 0},
                                                                    {"movable", movable}});
        CheckOutcome outcome = checkJcf(config, ethanolScene());
        EXPECT_TRUE(outcome.passed()) << config.dump() << "\n"
                                      << stageName(outcome.stage) << ": " << outcome.message;
      }
}

TEST_F(IssueConfigs, AnSsaoOfIntensityZeroRenders) {
  auto config = withLight(
      {{"name", "s"}, {"shader", "basic"}}, {{"type", "point"}, {"position", {0, 2, 3}}}, {"ao"},
      {{{"name", "ao"}, {"shader", "ssaoPost"}, {"properties", {{"intensity", 0}}}}});
  CheckOutcome outcome = checkJcf(config, ethanolScene());
  EXPECT_TRUE(outcome.passed()) << stageName(outcome.stage) << ": " << outcome.message;
}

// Found by the soak (seeds 329, 478): a small far_blur at half resolution put `nan` into the
// blur shader's tap table and the compile failed.
TEST_F(IssueConfigs, ATinyDofBlurCompilesAndRenders) {
  auto config = withLight(
      {{"name", "s"}, {"shader", "toon"}}, {{"type", "directional"}, {"position", {1, 1, 1}}},
      {"d"}, {{{"name", "d"}, {"shader", "dofPost"}, {"properties", {{"far_blur", 0.1}}}}});
  CheckOutcome outcome = checkJcf(config, ethanolScene());
  EXPECT_TRUE(outcome.passed()) << stageName(outcome.stage) << ": " << outcome.message;
}

}  // namespace
}  // namespace jcf::property
