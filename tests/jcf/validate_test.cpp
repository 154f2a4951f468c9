#include "jcf/validate.h"

#include <gtest/gtest.h>

#include "jcf/summary.h"

namespace jcf {
namespace {

const std::string kConfigs = std::string(JCF_SOURCE_DIR) + "/configs/";

const Diagnostic* findDiagnostic(const LoadResult& r, const std::string& pointer) {
  for (const auto& d : r.diagnostics.items())
    if (d.pointer == pointer) return &d;
  return nullptr;
}

// A minimal valid JCF with one replaceable shader definition.
std::string withShader(const std::string& shaderJson, const std::string& postEffects = "[]") {
  return R"({"mapping": {"atom": "s", "post_effects": )" + postEffects + R"(}, "shaders": [)" +
         shaderJson + R"(], "lights": [{"type": "directional", "position": [1, 1, 1]}]})";
}

TEST(PaperConfigs, AllFourAreValidAndKeepThePapersValues) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    LoadResult r = loadConfigFile(kConfigs + name + ".json");
    EXPECT_TRUE(r.config.has_value()) << name << "\n" << formatText(r.diagnostics);
    EXPECT_FALSE(r.diagnostics.hasErrors()) << name;
  }
  LoadResult ad = loadConfigFile(kConfigs + "advertisement.json");
  ASSERT_TRUE(ad.config);
  EXPECT_EQ(ad.config->mapping.post_effects, (std::vector<std::string>{"dof", "ssao"}));
  const auto& advert = std::get<BasicProperties>(ad.config->findShader("advert")->properties);
  EXPECT_DOUBLE_EQ(advert.smoothness, 0.15);
  EXPECT_DOUBLE_EQ(advert.metallic, 0.3);
  const auto& dof = std::get<DofProperties>(ad.config->findShader("dof")->properties);
  EXPECT_EQ(dof.layers, (std::array<double, 4>{0, 0, 0.7, 0.9}));
  EXPECT_EQ(std::get<SsaoProperties>(ad.config->findShader("ssao")->properties).samples, 16);

  LoadResult edu = loadConfigFile(kConfigs + "education.json");
  ASSERT_TRUE(edu.config);
  const auto& school = std::get<ToonProperties>(edu.config->findShader("school")->properties);
  EXPECT_DOUBLE_EQ(school.hull_size, 0.45);
  EXPECT_DOUBLE_EQ(school.bias, 0.65);
  EXPECT_EQ(school.steps, 4);
  EXPECT_FALSE(edu.config->findShader("toon")->used);
  ASSERT_EQ(edu.diagnostics.count(Severity::Warning), 1);  // the unused "toon" definition

  LoadResult sci = loadConfigFile(kConfigs + "scientific.json");
  ASSERT_TRUE(sci.config);
  EXPECT_TRUE(sci.config->camera.orthographic);
  EXPECT_TRUE(sci.config->mapping.post_effects.empty());

  LoadResult fut = loadConfigFile(kConfigs + "future.json");
  ASSERT_TRUE(fut.config);
  ASSERT_EQ(fut.config->mapping.objects.size(), 2u);
  EXPECT_EQ(fut.config->mapping.objects[0].shader, "future");
  EXPECT_EQ(fut.config->mapping.objects[1].shader, "basic");
  EXPECT_EQ(fut.config->findShader("future")->kind, ShaderKind::Toon);
}

TEST(Defaults, OmittedKeysTakeTheDocumentedDefaults) {
  LoadResult r = loadConfigText(withShader(R"({"name": "s", "shader": "toon"})"), "t.json");
  ASSERT_TRUE(r.config) << formatText(r.diagnostics);
  const auto& t = std::get<ToonProperties>(r.config->shaders[0].properties);
  EXPECT_DOUBLE_EQ(t.scale, 0.5);
  EXPECT_DOUBLE_EQ(t.bias, 0.5);
  EXPECT_DOUBLE_EQ(t.exponent, 1.0);
  EXPECT_EQ(t.steps, 4);
  EXPECT_EQ(t.color, (Rgb8{0, 0, 0}));
  EXPECT_DOUBLE_EQ(t.outline_bias, 0.0);
  EXPECT_DOUBLE_EQ(t.hull_size, 0.0);
  const Camera& c = r.config->camera;
  EXPECT_FALSE(c.orthographic);
  EXPECT_DOUBLE_EQ(c.fov, 40.0);
  EXPECT_DOUBLE_EQ(c.margin, 1.1);
  const Light& l = r.config->lights[0];
  EXPECT_EQ(l.color, (Rgb8{255, 255, 255}));
  EXPECT_DOUBLE_EQ(l.intensity, 1.0);
  EXPECT_EQ(l.shadow, ShadowType::None);
  EXPECT_FALSE(l.shadow_map);  // the default of the shadow type, below
  EXPECT_EQ(l.shadow_taps, 4);
  EXPECT_FALSE(l.movable);
}

// A JCF whose one light is `light` (the body of a light object after its type and position).
LoadResult withLight(const std::string& light) {
  return loadConfigText(R"({"mapping": {"atom": "s"}, "shaders": [{"name": "s", "shader": )"
                        R"("basic"}], "lights": [{"type": "directional", "position": [1, 1, 1], )" +
                            light + "}]}",
                        "t.json");
}

TEST(Validation, ShadowMapIsAPowerOfTwoUpToTheEs3TextureLimit) {
  for (int size : {256, 512, 1024, 2048}) {
    LoadResult r = withLight(R"("shadow": "hard", "shadow_map": )" + std::to_string(size));
    ASSERT_TRUE(r.config) << size << formatText(r.diagnostics);
    EXPECT_EQ(shadowMapSize(r.config->lights[0]), static_cast<std::uint32_t>(size));
    EXPECT_EQ(r.diagnostics.items().size(), 0u) << formatText(r.diagnostics);
  }
  struct Bad {
    const char* value;
    const char* fix;
  };
  for (Bad bad : {Bad{"1000", "did you mean 1024? (the sizes are powers of two from 256 to 2048)"},
                  Bad{"3000", "use 2048, the largest map every ES 3.0 device takes"},
                  Bad{"128", "use 256, the smallest map"}, Bad{"-1", "use 256, the smallest map"},
                  Bad{"512.0", "write 512 without the decimal point"},
                  Bad{"\"512\"", "write the number without quotes"}}) {
    LoadResult r = withLight(std::string(R"("shadow": "soft", "shadow_map": )") + bad.value);
    EXPECT_FALSE(r.config) << bad.value;
    const Diagnostic* d = findDiagnostic(r, "/lights/0/shadow_map");
    ASSERT_NE(d, nullptr) << bad.value;
    EXPECT_EQ(d->message.rfind("expected a shadow-map size of 256, 512, 1024 or 2048 texels per "
                               "side, got ",
                               0),
              0u)
        << d->message;
    EXPECT_EQ(d->fix, bad.fix) << bad.value;
  }
}

// The defaults come from the measured front (docs/accuracy.md "Shadows"): 2048 for a hard
// shadow, 1024 and 4 taps for a soft one; an unset map follows a change of "shadow".
TEST(Defaults, ShadowMapDefaultFollowsTheShadowType) {
  LoadResult hard = withLight(R"("shadow": "hard")");
  LoadResult soft = withLight(R"("shadow": "soft")");
  ASSERT_TRUE(hard.config && soft.config);
  EXPECT_EQ(shadowMapSize(hard.config->lights[0]), 2048u);
  EXPECT_EQ(shadowMapSize(soft.config->lights[0]), 1024u);
  EXPECT_EQ(soft.config->lights[0].shadow_taps, 4);
  Light changed = soft.config->lights[0];
  changed.shadow = ShadowType::Hard;
  EXPECT_EQ(shadowMapSize(changed), 2048u);
}

TEST(Validation, ShadowTapsAreOneToSixteenAndOnlyForSoftShadows) {
  LoadResult r = withLight(R"("shadow": "soft", "shadow_taps": 16)");
  ASSERT_TRUE(r.config) << formatText(r.diagnostics);
  EXPECT_EQ(r.config->lights[0].shadow_taps, 16);
  for (const char* value : {"0", "17"}) {
    LoadResult bad = withLight(std::string(R"("shadow": "soft", "shadow_taps": )") + value);
    EXPECT_FALSE(bad.config) << value;
    const Diagnostic* d = findDiagnostic(bad, "/lights/0/shadow_taps");
    ASSERT_NE(d, nullptr) << value;
    EXPECT_EQ(d->message, std::string("expected an integer in [1, 16], got ") + value);
  }
  // Valid but without effect: warnings that say what to change.
  LoadResult hard = withLight(R"("shadow": "hard", "shadow_taps": 4)");
  ASSERT_TRUE(hard.config) << formatText(hard.diagnostics);
  const Diagnostic* taps = findDiagnostic(hard, "/lights/0/shadow_taps");
  ASSERT_NE(taps, nullptr);
  EXPECT_EQ(taps->severity, Severity::Warning);
  EXPECT_EQ(taps->message,
            "shadow_taps only applies to a soft shadow; this light's shadow is "
            "\"hard\"");
  LoadResult none = withLight(R"("shadow_map": 512)");
  ASSERT_TRUE(none.config) << formatText(none.diagnostics);
  const Diagnostic* map = findDiagnostic(none, "/lights/0/shadow_map");
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(map->severity, Severity::Warning);
  EXPECT_EQ(map->fix, "set \"shadow\" to \"hard\" or \"soft\", or remove \"shadow_map\"");
}

TEST(DofLayers, FlatAndNestedFormsAreTheSame) {
  auto layersOf = [](const std::string& layers) {
    LoadResult r = loadConfigText(
        withShader(R"({"name": "s", "shader": "basic"}, {"name": "d", "shader": "dofPost",
                      "properties": {"layers": )" +
                       layers + "}}",
                   R"(["d"])"),
        "t.json");
    EXPECT_TRUE(r.config) << formatText(r.diagnostics);
    return r.config ? std::get<DofProperties>(r.config->findShader("d")->properties).layers
                    : std::array<double, 4>{};
  };
  EXPECT_EQ(layersOf("[0.1, 0.2, 0.6, 0.8]"), layersOf("[[0.1, 0.2, 0.6, 0.8]]"));
  EXPECT_EQ(layersOf("[0.5, 0.5, 0.5, 0.5]"), (std::array<double, 4>{0.5, 0.5, 0.5, 0.5}));
}

TEST(Validation, ErrorExampleFromTheIssueHasLineColumnAndPointer) {
  std::string text =
      "{\n\"mapping\": {\"atom\": \"s\"},\n\"shaders\": [{\"name\": \"s\", \"shader\": \"toon\",\n"
      "  \"properties\": {\"steps\": 0}}]}";
  LoadResult r = loadConfigText(text, "education.json");
  EXPECT_FALSE(r.config);
  const Diagnostic* d = findDiagnostic(r, "/shaders/0/properties/steps");
  ASSERT_NE(d, nullptr);
  const std::string expected =
      "education.json:4:27: error: /shaders/0/properties/steps: expected an integer in [1, 256], "
      "got 0\n";
  EXPECT_EQ(formatText(*d).substr(0, expected.size()), expected);
  EXPECT_EQ(d->position.line, 4);
  EXPECT_EQ(d->position.column, 27);
}

TEST(Validation, ScaleAndBiasMustNotCancel) {
  LoadResult r = loadConfigText(
      withShader(R"({"name": "s", "shader": "toon", "properties": {"scale": 1, "bias": -1}})"),
      "t.json");
  EXPECT_FALSE(r.config);
  ASSERT_NE(findDiagnostic(r, "/shaders/0/properties/bias"), nullptr);
  // A negative bias alone is fine (shading clamps at the terminator).
  LoadResult ok = loadConfigText(
      withShader(R"({"name": "s", "shader": "toon", "properties": {"scale": 1, "bias": -0.2}})"),
      "t.json");
  EXPECT_TRUE(ok.config) << formatText(ok.diagnostics);
}

// steps 1 is valid but draws only the ambient term (issue 13): a warning says so.
TEST(Validation, ASingleToonBandIsAWarning) {
  LoadResult one = loadConfigText(
      withShader(R"({"name": "s", "shader": "toon", "properties": {"steps": 1}})"), "t.json");
  ASSERT_TRUE(one.config) << formatText(one.diagnostics);
  const Diagnostic* d = findDiagnostic(one, "/shaders/0/properties/steps");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::Warning);
  EXPECT_NE(d->message.find("only the ambient term"), std::string::npos) << d->message;
  LoadResult two = loadConfigText(
      withShader(R"({"name": "s", "shader": "toon", "properties": {"steps": 2}})"), "t.json");
  EXPECT_EQ(findDiagnostic(two, "/shaders/0/properties/steps"), nullptr);
}

TEST(Validation, IntegersMustBeWrittenAsIntegers) {
  LoadResult r = loadConfigText(
      withShader(R"({"name": "s", "shader": "toon", "properties": {"steps": 4.0}})"), "t.json");
  ASSERT_FALSE(r.config);
  const Diagnostic* d = findDiagnostic(r, "/shaders/0/properties/steps");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message, "expected an integer in [1, 256], got 4.0");
  EXPECT_EQ(d->fix, "write 4 without the decimal point");
}

TEST(Validation, LargeAndNegativeIntegersDoNotWrap) {
  for (const char* value : {"18446744073709551615", "-9223372036854775808", "4294967300"}) {
    LoadResult r = loadConfigText(
        withShader(std::string(R"({"name": "s", "shader": "toon", "properties": {"steps": )") +
                   value + "}}"),
        "t.json");
    EXPECT_FALSE(r.config) << value;
    EXPECT_NE(findDiagnostic(r, "/shaders/0/properties/steps"), nullptr) << value;
  }
}

TEST(Validation, EveryErrorIsReportedAtOnce) {
  LoadResult r = loadConfigText(withShader(R"({"name": "s", "shader": "toon",
                    "properties": {"steps": 0, "exponent": -1, "hull_size": -1, "colr": 1}})"),
                                "t.json");
  EXPECT_EQ(r.diagnostics.count(Severity::Error), 4) << formatText(r.diagnostics);
}

TEST(Validation, DiagnosticsAreSortedByPosition) {
  LoadResult r = loadConfigFile(std::string(JCF_GOLDEN_DIR) + "/out_of_range.json");
  const auto& items = r.diagnostics.items();
  ASSERT_GT(items.size(), 5u);
  for (std::size_t i = 1; i < items.size(); ++i) {
    const auto& a = items[i - 1].position;
    const auto& b = items[i].position;
    EXPECT_TRUE(a.line < b.line || (a.line == b.line && a.column <= b.column));
  }
}

TEST(Validation, UnreadableFileIsAnErrorNotAnException) {
  LoadResult r = loadConfigFile("/nonexistent/dir/x.json");
  EXPECT_FALSE(r.config);
  ASSERT_EQ(r.diagnostics.items().size(), 1u);
  EXPECT_EQ(r.diagnostics.items()[0].message, "cannot open: No such file or directory");
}

TEST(Summary, ModelJsonListsEveryDefaultInAFixedOrder) {
  LoadResult r = loadConfigFile(kConfigs + "future.json");
  ASSERT_TRUE(r.config);
  nlohmann::ordered_json j = toJson(*r.config);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"camera", "mapping", "shaders", "lights"}));
  EXPECT_EQ(j["shaders"][2]["properties"]["resolution"], "half");
  EXPECT_EQ(j["lights"][1]["movable"], true);
  EXPECT_EQ(toJson(*r.config).dump(), j.dump());  // deterministic
}

}  // namespace
}  // namespace jcf
