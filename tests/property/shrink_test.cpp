// The shrinker against a stand-in failure with a known minimal form (no GL needed): "an
// ssaoPost with intensity 0 runs", the shape of a real planner bug.
#include "shrink.h"

#include <gtest/gtest.h>

#include "jcf_generator.h"

namespace jcf::property {
namespace {

using json = nlohmann::json;

bool runsSilentSsao(const json& c) {
  const json& mapping = c["mapping"];
  for (const auto& effect : mapping.value("post_effects", json::array()))
    for (const auto& s : c["shaders"])
      if (s["name"] == effect && s["shader"] == "ssaoPost" && s.contains("properties") &&
          s["properties"].contains("intensity") && s["properties"]["intensity"] == 0)
        return true;
  return false;
}

json firstConfigWhere(bool (*predicate)(const json&), std::uint64_t& seed) {
  for (seed = 1; seed < 10000; ++seed)
    if (json c = generateJcf(seed); predicate(c)) return c;
  return nullptr;
}

TEST(Shrink, ReducesAFailureToItsMinimalConfig) {
  std::uint64_t seed = 0;
  json failing = firstConfigWhere(runsSilentSsao, seed);
  ASSERT_FALSE(failing.is_null());
  ShrinkResult r = shrinkJcf(failing, [](const json& candidate) {
    EXPECT_TRUE(isValidJcf(candidate)) << "an invalid candidate reached the predicate";
    return runsSilentSsao(candidate);
  });
  SCOPED_TRACE("seed " + std::to_string(seed) + ", shrunk to " + r.config.dump());
  EXPECT_FALSE(r.exhausted);
  EXPECT_TRUE(runsSilentSsao(r.config));
  // Left: one mapped object with a definition without properties, and the one effect.
  EXPECT_EQ(r.config.size(), 2u) << "only mapping and shaders";
  ASSERT_EQ(r.config["shaders"].size(), 2u);
  ASSERT_EQ(r.config["mapping"].size(), 2u);
  ASSERT_EQ(r.config["mapping"]["post_effects"].size(), 1u);
  for (const auto& s : r.config["shaders"]) {
    if (s["shader"] == "ssaoPost")
      EXPECT_EQ(s["properties"], (json{{"intensity", 0}}));
    else
      EXPECT_FALSE(s.contains("properties"));
  }
}

TEST(Shrink, KeepsAConfigThatIsAlreadyMinimal) {
  json minimal = {{"mapping", {{"atom", "s"}}},
                  {"shaders", {{{"name", "s"}, {"shader", "basic"}}}}};
  ASSERT_TRUE(isValidJcf(minimal));
  ShrinkResult r = shrinkJcf(minimal, [](const json&) { return true; });
  EXPECT_EQ(r.config, minimal);
  EXPECT_EQ(r.steps, 0);
}

}  // namespace
}  // namespace jcf::property
