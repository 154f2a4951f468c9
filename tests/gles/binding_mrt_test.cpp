#include <gtest/gtest.h>

#include "gles_fixture.h"

namespace jcf::gles::test {
namespace {

constexpr const char* kTwoSamplersOneUsed = R"(#version 300 es
precision mediump float;
uniform sampler2D uUsed;
uniform sampler2D uUnused;
uniform float uScale;
layout(std140) uniform Used { vec4 tint; };
layout(std140) uniform Unused { vec4 nothing; };
out vec4 fragColor;
void main() { fragColor = texture(uUsed, vec2(0.5)) * uScale * tint; }
)";

TEST_F(GlesTest, BindingByNameReportsInactiveNames) {
  const GLuint prog = program(kFullScreenVertex, kTwoSamplersOneUsed);
  ASSERT_NE(prog, 0u);
  std::vector<BindingWarning> warnings =
      bindSamplersByName(prog, {{"uUsed", 2}, {"uUnused", 3}, {"uMisspelt", 4}, {"uScale", 5}});
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0].name, "uUnused");
  EXPECT_NE(warnings[0].message.find("not an active"), std::string::npos);
  EXPECT_EQ(warnings[1].name, "uMisspelt");
  EXPECT_EQ(warnings[2].name, "uScale");
  EXPECT_NE(warnings[2].message.find("not a sampler"), std::string::npos);
  GLint unit = -1;
  glGetUniformiv(prog, glGetUniformLocation(prog, "uUsed"), &unit);
  EXPECT_EQ(unit, 2);
  GLint current = -1;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  EXPECT_EQ(current, 0);  // restored

  // A std140 block may stay active even when unreferenced (Mesa keeps "Unused"), so only a
  // name that is in no block is certain to be inactive everywhere.
  warnings = bindUniformBlocksByName(prog, {{"Used", 1}, {"Missing", 2}, {"Used", 100000}});
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0].name, "Missing");
  EXPECT_NE(warnings[0].message.find("not active"), std::string::npos);
  EXPECT_NE(warnings[1].message.find("GL_MAX_UNIFORM_BUFFER_BINDINGS"), std::string::npos);
  GLint binding = -1;
  glGetActiveUniformBlockiv(prog, glGetUniformBlockIndex(prog, "Used"), GL_UNIFORM_BLOCK_BINDING,
                            &binding);
  EXPECT_EQ(binding, 1);
  EXPECT_EQ(checkGlError("binding"), "");
}

constexpr const char* kTwoTargets = R"(#version 300 es
precision mediump float;
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outMask;
void main() {
  outColor = vec4(0.0, 1.0, 0.0, 1.0);
  outMask = vec4(0.5, 0.9, 0.9, 0.9);  // R8 keeps only red
}
)";

TEST_F(GlesTest, MultipleRenderTargetsBothReadBack) {
  std::string error;
  std::optional<Framebuffer> fb =
      Framebuffer::create(16, 8, {ColorFormat::Rgba8, ColorFormat::R8}, error);
  ASSERT_TRUE(fb.has_value()) << error;
  ASSERT_EQ(fb->colorAttachmentCount(), 2u);
  fb->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const GLuint prog = program(kFullScreenVertex, kTwoTargets);
  ASSERT_NE(prog, 0u);
  glUseProgram(prog);
  drawFullScreen();
  ASSERT_EQ(checkGlError("mrt draw"), "");

  const Rgba color = pixelAt(fb->readPixelsRgba8(0), 16, 3, 3);
  EXPECT_EQ(color.r, 0);
  EXPECT_EQ(color.g, 255);
  EXPECT_EQ(color.a, 255);
  const Rgba mask = pixelAt(fb->readPixelsRgba8(1), 16, 3, 3);
  EXPECT_NEAR(mask.r, 128, 1);
  EXPECT_EQ(mask.g, 0);
  EXPECT_EQ(mask.b, 0);
  EXPECT_EQ(mask.a, 255);
}

}  // namespace
}  // namespace jcf::gles::test
