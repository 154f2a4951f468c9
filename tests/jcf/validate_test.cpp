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
  EXPECT_FALSE(l.movable);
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
