// What the bundle's srgba8 targets rely on, on the implementation under test (docs/accuracy.md
// "Colour encoding"): a draw into SRGB8_ALPHA8 encodes, glReadPixels returns the stored
// (encoded) bytes (llvmpipe rounds its encode within one level), a LINEAR fetch decodes before
// it filters (ES 3.0 allows either order), and
// a multisample resolve into sRGB storage averages light.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "gles_fixture.h"
#include "jcf/bundle/srgb.h"

namespace jcf::gles::test {
namespace {

constexpr const char* kWriteHalf = R"(#version 300 es
precision highp float;
uniform float uValue;
out vec4 oColor;
void main() { oColor = vec4(vec3(uValue), uValue); }
)";

constexpr const char* kSampleMiddle = R"(#version 300 es
precision highp float;
uniform sampler2D uTexture;
out vec4 oColor;
void main() { oColor = texture(uTexture, vec2(0.5, 0.5)); }
)";

GLuint texture(GLenum format, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexStorage2D(GL_TEXTURE_2D, 1, format, w, h);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

GLuint framebufferOf(GLuint tex) {
  GLuint fb = 0;
  glGenFramebuffers(1, &fb);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  return fb;
}

std::vector<std::uint8_t> readAll(int w, int h) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w * h * 4));
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  return out;
}

// The byte an exact encode stores (jcf/bundle/srgb.h, what the compiler and runtime use).
int encoded(double linear) {
  return static_cast<int>(std::lround(255 * bundle::linearToSrgb(linear)));
}

TEST_F(GlesTest, SrgbStorageEncodesOnWriteAndReadsBackEncoded) {
  GLuint tex = texture(GL_SRGB8_ALPHA8, 4, 4);
  GLuint fb = framebufferOf(tex);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, 4, 4);
  GLuint p = program(kFullScreenVertex, kWriteHalf);
  glUseProgram(p);
  glUniform1f(glGetUniformLocation(p, "uValue"), 0.5f);
  drawFullScreen();
  const Rgba px = pixelAt(readAll(4, 4), 4, 1, 1);
  EXPECT_NEAR(px.r, encoded(0.5), 1) << "sRGB storage encodes light on write, readback is raw";
  EXPECT_EQ(px.a, 128) << "alpha is stored linearly";
  // A clear converts like a write.
  const GLfloat quarter[4] = {0.25f, 0.25f, 0.25f, 1};
  glClearBufferfv(GL_COLOR, 0, quarter);
  EXPECT_NEAR(pixelAt(readAll(4, 4), 4, 0, 0).r, encoded(0.25), 1);
  EXPECT_TRUE(checkGlError("srgb write").empty());
  glDeleteFramebuffers(1, &fb);
  glDeleteTextures(1, &tex);
}

TEST_F(GlesTest, SrgbTexturesDecodeBeforeTheyFilter) {
  // Texels black and white; a LINEAR fetch between them is 0.5 in light when each texel is
  // decoded first (what the DoF blurs' bilinear taps need), 0.214 when filtered encoded.
  GLuint src = texture(GL_SRGB8_ALPHA8, 2, 1);
  const std::uint8_t texels[8] = {0, 0, 0, 255, 255, 255, 255, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  GLuint dst = texture(GL_RGBA8, 1, 1);
  GLuint fb = framebufferOf(dst);
  glViewport(0, 0, 1, 1);
  GLuint p = program(kFullScreenVertex, kSampleMiddle);
  glUseProgram(p);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, src);
  glUniform1i(glGetUniformLocation(p, "uTexture"), 0);
  drawFullScreen();
  const Rgba px = pixelAt(readAll(1, 1), 1, 0, 0);
  std::printf(
      "LINEAR fetch half-way between sRGB black and white: %d (decode first: 128, "
      "filter first: 55)\n",
      px.r);
  EXPECT_NEAR(px.r, 128, 1);
  EXPECT_TRUE(checkGlError("srgb filter").empty());
  glDeleteFramebuffers(1, &fb);
  glDeleteTextures(1, &dst);
  glDeleteTextures(1, &src);
}

TEST_F(GlesTest, MultisampleResolveIntoSrgbStorageAveragesLight) {
  // Half the samples white over black (alpha to coverage at 0.5 on 4 samples), resolved by a
  // blit into sRGB storage: light 0.5 is byte 188; averaging encoded values would give 128.
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_SRGB8_ALPHA8, 8, 8);
  GLuint ms = 0;
  glGenFramebuffers(1, &ms);
  glBindFramebuffer(GL_FRAMEBUFFER, ms);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, 8, 8);
  const GLfloat black[4] = {0, 0, 0, 1};
  glClearBufferfv(GL_COLOR, 0, black);
  GLuint p = program(kFullScreenVertex, R"(#version 300 es
precision highp float;
out vec4 oColor;
void main() { oColor = vec4(1.0, 1.0, 1.0, 0.5); }
)");
  glUseProgram(p);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  drawFullScreen();
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  GLuint resolved = texture(GL_SRGB8_ALPHA8, 8, 8);
  GLuint fb = framebufferOf(resolved);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb);
  glBlitFramebuffer(0, 0, 8, 8, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  const Rgba px = pixelAt(readAll(8, 8), 8, 4, 4);
  std::printf("4x resolve of half white into sRGB storage: %d (light: 188, encoded: 128)\n", px.r);
  EXPECT_NEAR(px.r, 188, 2);
  EXPECT_TRUE(checkGlError("srgb resolve").empty());
  glDeleteFramebuffers(1, &fb);
  glDeleteFramebuffers(1, &ms);
  glDeleteTextures(1, &resolved);
  glDeleteRenderbuffers(1, &rb);
}

// How exactly this implementation encodes: every light value v = i / 1024 written into sRGB
// storage against the exact transfer function. Printed for the docs; held within one level.
TEST_F(GlesTest, SrgbStorageEncodeIsWithinOneLevel) {
  constexpr int kN = 1024;
  GLuint tex = texture(GL_SRGB8_ALPHA8, kN, 1);
  GLuint fb = framebufferOf(tex);
  glViewport(0, 0, kN, 1);
  GLuint p = program(kFullScreenVertex, R"(#version 300 es
precision highp float;
out vec4 oColor;
void main() { oColor = vec4(vec3(floor(gl_FragCoord.x) / 1024.0), 1.0); }
)");
  glUseProgram(p);
  drawFullScreen();
  const std::vector<std::uint8_t> px = readAll(kN, 1);
  int worst = 0, off = 0;
  for (int i = 0; i < kN; ++i) {
    const int d = std::abs(px[static_cast<std::size_t>(i * 4)] - encoded(i / 1024.0));
    worst = std::max(worst, d);
    off += d > 0;
  }
  std::printf("sRGB storage encode: %d of %d values off, by at most %d level(s)\n", off, kN, worst);
  EXPECT_LE(worst, 1);
  glDeleteFramebuffers(1, &fb);
  glDeleteTextures(1, &tex);
}

}  // namespace
}  // namespace jcf::gles::test
