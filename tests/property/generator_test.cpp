// The generator itself: reproducible, always valid, and reaching every part of the schema
// (each shader kind, light type and shadow mode, the edge values the property is meant for).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "jcf/validate.h"
#include "jcf_generator.h"

namespace jcf::property {
namespace {

using json = nlohmann::json;
constexpr std::uint64_t kSeeds = 3000;

TEST(JcfGenerator, ASeedAlwaysGivesTheSameConfig) {
  for (std::uint64_t seed : {0ull, 1ull, 42ull, 0xFFFFFFFFFFFFFFFFull})
    EXPECT_EQ(generateJcf(seed), generateJcf(seed)) << seed;
  EXPECT_NE(generateJcf(1), generateJcf(2));
}

TEST(JcfGenerator, EveryConfigIsValid) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    std::string text = generateJcf(seed).dump(2);
    LoadResult loaded = loadConfigText(text, "generated.json");
    ASSERT_TRUE(loaded.config.has_value()) << "seed " << seed << ":\n"
                                           << formatText(loaded.diagnostics) << text;
  }
}

// The features of one config the property has to reach.
std::set<std::string> featuresOf(const json& c) {
  std::set<std::string> f;
  const json& mapping = c["mapping"];
  std::map<std::string, std::string> kindOf;
  for (const auto& s : c["shaders"]) {
    kindOf[s["name"]] = s["shader"];
    if (!s.contains("properties")) f.insert("properties omitted");
    const json p = s.value("properties", json::object());
    std::string kind = s["shader"];
    for (const auto& [key, value] : p.items()) f.insert(kind + "." + key);
    if (kind == "toon" && p.value("steps", 0) == 1) f.insert("toon steps 1");
    if (kind == "toon" && p.contains("hull_size") && p["hull_size"] == 0) f.insert("hull_size 0");
    if (kind == "ssaoPost" && p.value("samples", 0) == 256) f.insert("ssao samples 256");
    if (kind == "ssaoPost" && p.value("blur", 0) == 16) f.insert("ssao blur 16");
    if (kind == "dofPost" && p.value("near_blur", 0.0) == 32) f.insert("dof near_blur 32");
    if (kind == "ssaoPost" && p.contains("intensity") && p["intensity"] == 0)
      f.insert("ssao intensity 0");
    if (p.contains("layers")) {
      json l = p["layers"].size() == 1 ? p["layers"][0] : p["layers"];
      if (l == json{0.0, 0.0, 0.7, 0.9}) f.insert("layers paper");
      if (l == json{0.0, 0.0, 1.0, 1.0}) f.insert("layers 0 0 1 1");
      if (p["layers"].size() == 1) f.insert("layers nested");
    }
  }
  for (const char* object : {"atom", "connector"})
    if (mapping.contains(object)) f.insert(object + std::string(" -> ") + kindOf[mapping[object]]);
  std::set<std::string> used{mapping.value("atom", ""), mapping.value("connector", "")};
  json chain = mapping.value("post_effects", json::array());
  f.insert("chain " + std::to_string(chain.size()));
  std::string order;
  for (const auto& e : chain) {
    if (used.count(e)) f.insert("repeated effect");
    used.insert(e);
    order += kindOf[e] + " ";
  }
  if (order.find("dofPost ssaoPost") != std::string::npos) f.insert("dof before ssao");
  if (order.find("ssaoPost dofPost") != std::string::npos) f.insert("ssao before dof");
  for (const auto& s : c["shaders"])
    if (!used.count(s["name"])) f.insert("unused " + s["shader"].get<std::string>());
  if (!c.contains("camera")) f.insert("camera omitted");
  bool ortho = c.contains("camera") && c["camera"].value("orthographic", false);
  if (c.contains("camera") && c["camera"].contains("msaa"))
    f.insert("msaa " + std::to_string(c["camera"]["msaa"].get<int>()));
  f.insert(ortho ? "orthographic" : "perspective");
  if (!c.contains("lights")) f.insert("lights omitted");
  json lights = c.value("lights", json::array());
  f.insert(std::to_string(lights.size()) + " lights");
  for (const auto& l : lights) {
    std::string type = l["type"];
    f.insert(type + " shadow " + l.value("shadow", "omitted"));
    if (l.contains("strength") && l["strength"] == 0 && l.value("shadow", "none") != "none")
      f.insert("shadow strength 0");
    if (l.contains("movable")) f.insert(l["movable"] ? "movable" : "not movable");
    if (l.contains("shadow_map")) f.insert("shadow_map");
    if (l.contains("shadow_taps")) f.insert("shadow_taps");
  }
  return f;
}

TEST(JcfGenerator, ReachesEveryPartOfTheSchema) {
  std::set<std::string> seen;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) seen.merge(featuresOf(generateJcf(seed)));
  std::vector<std::string> expected{"atom -> basic",
                                    "atom -> toon",
                                    "connector -> basic",
                                    "connector -> toon",
                                    "chain 0",
                                    "chain 1",
                                    "chain 2",
                                    "chain 3",
                                    "repeated effect",
                                    "dof before ssao",
                                    "ssao before dof",
                                    "unused basic",
                                    "unused toon",
                                    "unused ssaoPost",
                                    "unused dofPost",
                                    "camera omitted",
                                    "orthographic",
                                    "perspective",
                                    "lights omitted",
                                    "0 lights",
                                    "1 lights",
                                    "2 lights",
                                    "3 lights",
                                    "4 lights",
                                    "shadow strength 0",
                                    "movable",
                                    "not movable",
                                    "properties omitted",
                                    "toon steps 1",
                                    "hull_size 0",
                                    "ssao intensity 0",
                                    "layers paper",
                                    "layers 0 0 1 1",
                                    "layers nested",
                                    "msaa 1",
                                    "msaa 2",
                                    "msaa 4",
                                    "shadow_map",
                                    "shadow_taps"};
  for (const char* type : {"point", "directional"})
    for (const char* shadow : {"none", "hard", "soft", "omitted"})
      expected.push_back(std::string(type) + " shadow " + shadow);
  // Every property key of every kind (docs/jcf.md).
  for (const char* key : {"smoothness", "metallic", "color"})
    expected.push_back("basic." + std::string(key));
  for (const char* key :
       {"scale", "bias", "exponent", "steps", "color", "outline_bias", "hull_size", "albedo"})
    expected.push_back("toon." + std::string(key));
  for (const char* key :
       {"samples", "radius", "intensity", "bias", "blur", "noise_size", "resolution"})
    expected.push_back("ssaoPost." + std::string(key));
  for (const char* key : {"layers", "near_blur", "far_blur", "resolution"})
    expected.push_back("dofPost." + std::string(key));
  for (const auto& feature : expected) EXPECT_TRUE(seen.count(feature)) << feature;
}

}  // namespace
}  // namespace jcf::property
