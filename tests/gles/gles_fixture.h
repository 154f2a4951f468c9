#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "jcf/gles/framebuffer.h"
#include "jcf/gles/gl_error.h"
#include "jcf/gles/headless_context.h"
#include "jcf/gles/program_builder.h"

namespace jcf::gles::test {

// A fresh headless context per test. No context is a failure, never a skip.
class GlesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = HeadlessContext::create(error);
    ASSERT_TRUE(context_.has_value()) << "no headless GLES context: " << error;
  }
  void TearDown() override {
    for (GLuint program : programs_) glDeleteProgram(program);
    programs_.clear();
    context_.reset();
  }

  // Builds a program that must link; deleted in TearDown.
  GLuint program(const char* vertex, const char* fragment) {
    ProgramBuild build = buildProgram(vertex, fragment);
    EXPECT_TRUE(build.ok) << build.log;
    if (build.ok) programs_.push_back(build.program);
    return build.program;
  }

  std::optional<HeadlessContext> context_;
  std::vector<GLuint> programs_;
};

// A triangle covering the viewport from gl_VertexID alone: draw with glDrawArrays(TRIANGLES, 0, 3)
// and no vertex buffers.
inline constexpr const char* kFullScreenVertex = R"(#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

struct Rgba {
  int r, g, b, a;
};

inline Rgba pixelAt(const std::vector<std::uint8_t>& rgba, int width, int x, int yFromTop) {
  const std::size_t i = (static_cast<std::size_t>(yFromTop) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

inline void drawFullScreen() {
  GLuint vao = 0;  // ES 3.0 draws without attributes, but a bound VAO keeps every driver happy
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vao);
}

}  // namespace jcf::gles::test
