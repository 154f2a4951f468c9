#include <gtest/gtest.h>

#include <regex>

#include "gles_fixture.h"

namespace jcf::gles::test {
namespace {

constexpr const char* kColorVertex = R"(#version 300 es
out vec3 vColor;
void main() {
  vColor = vec3(1.0, 0.5, 0.25);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
)";

constexpr const char* kColorFragment = R"(#version 300 es
precision mediump float;
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";

TEST_F(GlesTest, ValidPairLinks) {
  ProgramBuild build = buildProgram(kColorVertex, kColorFragment);
  ASSERT_TRUE(build.ok) << build.log;
  EXPECT_NE(build.program, 0u);
  EXPECT_EQ(glIsProgram(build.program), GL_TRUE);
  // The shaders were deleted after link: nothing stays attached.
  GLint attached = -1;
  glGetProgramiv(build.program, GL_ATTACHED_SHADERS, &attached);
  EXPECT_EQ(attached, 0);
  glDeleteProgram(build.program);
  EXPECT_TRUE(checkGlError("valid pair").empty());
}

TEST_F(GlesTest, FragmentCompileErrorNamesStageAndLine) {
  const char* broken = R"(#version 300 es
precision mediump float;
out vec4 fragColor;
void main() {
  fragColor = vec4(undefinedThing, 1.0);
}
)";
  ProgramBuild build = buildProgram(kColorVertex, broken);
  EXPECT_FALSE(build.ok);
  EXPECT_EQ(build.program, 0u);
  std::cout << build.log;
  EXPECT_NE(build.log.find("fragment shader: "), std::string::npos) << build.log;
  EXPECT_EQ(build.log.find("vertex shader: "), std::string::npos) << build.log;
  // Mesa: "fragment shader: 0:5(20): error: `undefinedThing' undeclared"; the line is 5.
  EXPECT_TRUE(std::regex_search(build.log, std::regex(R"(fragment shader: .*\b0:5\b)")))
      << build.log;
}

TEST_F(GlesTest, VertexCompileErrorIsReportedAsVertex) {
  ProgramBuild build =
      buildProgram("#version 300 es\nvoid main() { gl_Position = 1; }\n", kColorFragment);
  EXPECT_FALSE(build.ok);
  EXPECT_NE(build.log.find("vertex shader: "), std::string::npos) << build.log;
}

TEST_F(GlesTest, MissingVaryingFailsAtLink) {
  const char* vertexWithoutColor = R"(#version 300 es
void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
)";
  ProgramBuild build = buildProgram(vertexWithoutColor, kColorFragment);
  std::cout << build.log;
  EXPECT_FALSE(build.ok);
  EXPECT_EQ(build.program, 0u);
  EXPECT_NE(build.log.find("link: "), std::string::npos) << build.log;
}

TEST_F(GlesTest, VaryingTypeMismatchFailsAtLink) {
  const char* vertexVec4 = R"(#version 300 es
out vec4 vColor;
void main() { vColor = vec4(1.0); gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
)";
  ProgramBuild build = buildProgram(vertexVec4, kColorFragment);
  std::cout << build.log;
  EXPECT_FALSE(build.ok);
  EXPECT_NE(build.log.find("link: "), std::string::npos) << build.log;
  EXPECT_NE(build.log.find("vColor"), std::string::npos) << build.log;
}

}  // namespace
}  // namespace jcf::gles::test
