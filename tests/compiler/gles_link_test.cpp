// Every emitted variant of every config compiles and links in a real OpenGL ES 3 driver
// (Mesa llvmpipe through EGL surfaceless), and the bundle's reflection matches what the
// driver reports: attribute locations, samplers bound by name, the uniforms it lists.
#include <gtest/gtest.h>

#include <GLES3/gl3.h>

#include <set>

#include "compile_test_support.h"
#include "jcf/gles/headless_context.h"
#include "jcf/gles/program_builder.h"

namespace jcf::testing {
namespace {

std::set<std::string> activeUniforms(GLuint program) {
  GLint count = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  std::set<std::string> names;
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, static_cast<GLuint>(i), sizeof name, &length, &size, &type, name);
    std::string n(name, static_cast<std::size_t>(length));
    if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0) n.resize(n.size() - 3);
    names.insert(n);
  }
  return names;
}

void linkEveryProgram(const bundle::Bundle& b, const std::string& config) {
  for (const auto& program : b.programs) {
    SCOPED_TRACE(config + " " + program.name);
    gles::ProgramBuild built = gles::buildProgram(program.vertexSource, program.fragmentSource);
    ASSERT_TRUE(built.ok) << built.log << "\n--- vertex\n"
                          << program.vertexSource << "\n--- fragment\n"
                          << program.fragmentSource;
    for (const auto& a : program.attributes)
      EXPECT_EQ(glGetAttribLocation(built.program, a.name.c_str()), static_cast<GLint>(a.location))
          << a.name;
    std::vector<std::pair<std::string, GLuint>> units;
    for (const auto& s : program.samplers) units.push_back({s.name, s.unit});
    EXPECT_TRUE(gles::bindSamplersByName(built.program, units).empty());
    // The driver's active uniforms are exactly the bundle's uniforms and samplers.
    std::set<std::string> expected;
    for (const auto& u : program.uniforms) expected.insert(u.name);
    for (const auto& s : program.samplers) expected.insert(s.name);
    EXPECT_EQ(activeUniforms(built.program), expected);
    glDeleteProgram(built.program);
  }
}

class GlesLink : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = gles::HeadlessContext::create(error);
    ASSERT_TRUE(context_.has_value()) << error;
  }
  std::optional<gles::HeadlessContext> context_;
};

TEST_F(GlesLink, EveryVariantOfThePaperConfigsLinks) {
  for (const char* name : {"advertisement", "education", "scientific", "future"})
    linkEveryProgram(compilePaperConfig(name).bundle, name);
}

TEST_F(GlesLink, VariantsAcrossTheParameterSpaceLink) {
  const std::vector<std::string> shaders{
      R"("shader": "toon", "properties": {"exponent": 2.5, "steps": 7, "outline_bias": 0.3, "hull_size": 0.2})",
      R"("shader": "toon", "properties": {"steps": 1, "albedo": [200, 10, 10]})",
      R"("shader": "basic", "properties": {"smoothness": 1, "metallic": 1, "color": [255, 255, 255]})",
  };
  const std::string post =
      R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"samples": 8, "blur": 0, "resolution": "half"}},
         {"name": "d", "shader": "dofPost", "properties": {"layers": [0.1, 0.2, 0.6, 0.8], "resolution": "full"}})";
  for (bool ortho : {false, true})
    for (const auto& shader : shaders) {
      auto out = compileText(singleShaderConfig(shader, post, R"(["ao", "d"])", ortho));
      linkEveryProgram(out.bundle, shader + (ortho ? " ortho" : " persp"));
    }
}

TEST_F(GlesLink, MovableAndShadowedLightsOnEverySlotLink) {
  const std::string text = R"({
    "mapping": {"atom": "s", "connector": "s"},
    "shaders": [{"name": "s", "shader": "basic"}],
    "lights": [
      {"type": "directional", "position": [1, 1, 1], "shadow": "soft"},
      {"type": "point", "position": [2, 0, 2], "shadow": "hard", "movable": true},
      {"type": "point", "position": [0, 0.5, 0], "movable": true},
      {"type": "directional", "position": [-1, 0, 1]}]})";
  linkEveryProgram(compileText(text).bundle, "four lights");
}

}  // namespace
}  // namespace jcf::testing
