#include <gtest/gtest.h>

#include "gles_fixture.h"

namespace jcf::gles::test {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

constexpr const char* kUniformColorFragment = R"(#version 300 es
precision mediump float;
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; }
)";

// Red encodes the window row: 0 at the bottom row, 255 at the top.
constexpr const char* kRowGradientFragment = R"(#version 300 es
precision highp float;
uniform float uHeight;
out vec4 fragColor;
void main() { fragColor = vec4((gl_FragCoord.y - 0.5) / (uHeight - 1.0), 0.0, 0.0, 1.0); }
)";

TEST_F(GlesTest, ClearDrawAndScissor) {
  std::string error;
  std::optional<Framebuffer> fb = Framebuffer::create(kWidth, kHeight, error);
  ASSERT_TRUE(fb.has_value()) << error;
  fb->bind();
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::vector<std::uint8_t> cleared = fb->readPixelsRgba8();
  ASSERT_EQ(cleared.size(), std::size_t{kWidth * kHeight * 4});
  const Rgba c = pixelAt(cleared, kWidth, 10, 10);
  EXPECT_EQ(c.r, 0);
  EXPECT_EQ(c.b, 255);

  const GLuint prog = program(kFullScreenVertex, kUniformColorFragment);
  ASSERT_NE(prog, 0u);
  glUseProgram(prog);
  const GLint color = glGetUniformLocation(prog, "uColor");
  ASSERT_GE(color, 0);
  glUniform4f(color, 1.0f, 0.5f, 0.0f, 1.0f);
  drawFullScreen();
  ASSERT_EQ(checkGlError("draw"), "");

  std::vector<std::uint8_t> drawn = fb->readPixelsRgba8();
  for (auto [x, y] : {std::pair{0, 0},
                      {kWidth - 1, 0},
                      {0, kHeight - 1},
                      {kWidth - 1, kHeight - 1},
                      {kWidth / 2, kHeight / 2}}) {
    const Rgba p = pixelAt(drawn, kWidth, x, y);
    EXPECT_EQ(p.r, 255) << x << "," << y;
    EXPECT_NEAR(p.g, 128, 1) << x << "," << y;
    EXPECT_EQ(p.b, 0) << x << "," << y;
    EXPECT_EQ(p.a, 255) << x << "," << y;
  }

  // Scissor: window x in [8, 24), window y in [4, 12) (bottom-left origin).
  glEnable(GL_SCISSOR_TEST);
  glScissor(8, 4, 16, 8);
  glUniform4f(color, 0.0f, 1.0f, 0.0f, 1.0f);
  drawFullScreen();
  glDisable(GL_SCISSOR_TEST);
  std::vector<std::uint8_t> scissored = fb->readPixelsRgba8();
  int changed = 0;
  for (int yTop = 0; yTop < kHeight; ++yTop) {
    const int windowY = kHeight - 1 - yTop;
    for (int x = 0; x < kWidth; ++x) {
      const bool inside = x >= 8 && x < 24 && windowY >= 4 && windowY < 12;
      const Rgba p = pixelAt(scissored, kWidth, x, yTop);
      if (inside) {
        ++changed;
        ASSERT_TRUE(p.r == 0 && p.g == 255) << "inside " << x << "," << yTop;
      } else {
        ASSERT_TRUE(p.r == 255 && p.g >= 127 && p.g <= 129) << "outside " << x << "," << yTop;
      }
    }
  }
  EXPECT_EQ(changed, 16 * 8);
}

TEST_F(GlesTest, ReadPixelsReturnsTopRowFirst) {
  std::string error;
  std::optional<Framebuffer> fb = Framebuffer::create(kWidth, kHeight, error);
  ASSERT_TRUE(fb.has_value()) << error;
  fb->bind();
  const GLuint prog = program(kFullScreenVertex, kRowGradientFragment);
  ASSERT_NE(prog, 0u);
  glUseProgram(prog);
  glUniform1f(glGetUniformLocation(prog, "uHeight"), static_cast<float>(kHeight));
  drawFullScreen();
  std::vector<std::uint8_t> pixels = fb->readPixelsRgba8();
  ASSERT_FALSE(pixels.empty());
  // Row 0 of the result is the top of the image: the largest gl_FragCoord.y.
  EXPECT_EQ(pixelAt(pixels, kWidth, 5, 0).r, 255);
  EXPECT_EQ(pixelAt(pixels, kWidth, 5, kHeight - 1).r, 0);
  for (int y = 1; y < kHeight; ++y) {
    EXPECT_LT(pixelAt(pixels, kWidth, 5, y).r, pixelAt(pixels, kWidth, 5, y - 1).r) << y;
  }
}

TEST_F(GlesTest, InvalidFramebufferRequestsFailWithReason) {
  std::string error;
  EXPECT_FALSE(Framebuffer::create(0, 16, error).has_value());
  EXPECT_NE(error.find("0x16"), std::string::npos) << error;
  EXPECT_FALSE(Framebuffer::create(16, 16, std::vector<ColorFormat>(64, ColorFormat::R8), error)
                   .has_value());
  EXPECT_NE(error.find("colour attachments"), std::string::npos) << error;
  std::optional<Framebuffer> fb = Framebuffer::create(4, 4, error);
  ASSERT_TRUE(fb.has_value()) << error;
  EXPECT_TRUE(fb->readPixelsRgba8(1).empty());  // no second attachment
}

}  // namespace
}  // namespace jcf::gles::test
