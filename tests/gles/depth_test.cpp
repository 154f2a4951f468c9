#include <gtest/gtest.h>

#include "gles_fixture.h"

namespace jcf::gles::test {
namespace {

constexpr const char* kWriteDepthFragment = R"(#version 300 es
precision highp float;
out vec4 fragColor;
void main() {
  gl_FragDepth = 0.25;
  fragColor = vec4(1.0);
}
)";

constexpr const char* kShowDepthFragment = R"(#version 300 es
precision highp float;
uniform highp sampler2D uDepth;
out vec4 fragColor;
void main() {
  float d = texelFetch(uDepth, ivec2(gl_FragCoord.xy), 0).r;
  fragColor = vec4(d, d, d, 1.0);
}
)";

TEST_F(GlesTest, FragDepthLandsInTheSampleableDepthTexture) {
  constexpr int w = 32;
  constexpr int h = 16;
  std::string error;
  std::optional<Framebuffer> depthPass = Framebuffer::create(w, h, error);
  ASSERT_TRUE(depthPass.has_value()) << error;
  std::optional<Framebuffer> showPass = Framebuffer::create(w, h, error);
  ASSERT_TRUE(showPass.has_value()) << error;

  depthPass->bind();
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  const GLuint write = program(kFullScreenVertex, kWriteDepthFragment);
  ASSERT_NE(write, 0u);
  glUseProgram(write);
  drawFullScreen();
  glDisable(GL_DEPTH_TEST);

  showPass->bind();
  const GLuint show = program(kFullScreenVertex, kShowDepthFragment);
  ASSERT_NE(show, 0u);
  ASSERT_TRUE(bindSamplersByName(show, {{"uDepth", 3}}).empty());
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, depthPass->depthTexture());
  glUseProgram(show);
  drawFullScreen();
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  ASSERT_EQ(checkGlError("depth passes"), "");

  std::vector<std::uint8_t> pixels = showPass->readPixelsRgba8();
  ASSERT_FALSE(pixels.empty());
  for (auto [x, y] : {std::pair{0, 0}, {w - 1, h - 1}, {w / 2, h / 2}}) {
    const Rgba p = pixelAt(pixels, w, x, y);
    EXPECT_NEAR(p.r, 64, 1) << x << "," << y;  // 0.25 * 255 = 63.75
    EXPECT_EQ(p.a, 255);
  }
}

}  // namespace
}  // namespace jcf::gles::test
