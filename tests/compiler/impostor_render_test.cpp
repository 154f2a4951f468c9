// Renders the compiler's own surface variants in Mesa llvmpipe: one atom and one bond, under
// both projections, and checks the ray-cast impostors against the analytic silhouette.
#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include <cmath>

#include "compile_test_support.h"
#include "jcf/gles/framebuffer.h"
#include "jcf/gles/headless_context.h"
#include "jcf/gles/program_builder.h"

namespace jcf::testing {
namespace {

constexpr int kSize = 64;
constexpr float kDistance = 10, kNear = 5, kFar = 15;
constexpr float kTanHalfFov = 0.36397023f;  // tan(20 degrees)
constexpr float kOrthoHalf = 4;

std::array<float, 16> projection(bool orthographic) {
  std::array<float, 16> m{};  // column-major
  if (orthographic) {
    m[0] = m[5] = 1 / kOrthoHalf;
    m[10] = -2 / (kFar - kNear);
    m[14] = -(kFar + kNear) / (kFar - kNear);
    m[15] = 1;
  } else {
    m[0] = m[5] = 1 / kTanHalfFov;
    m[10] = -(kFar + kNear) / (kFar - kNear);
    m[11] = -1;
    m[14] = -2 * kFar * kNear / (kFar - kNear);
  }
  return m;
}

class ImpostorRender : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    std::string error;
    context_ = gles::HeadlessContext::create(error);
    ASSERT_TRUE(context_) << error;
    framebuffer_ = gles::Framebuffer::create(kSize, kSize, error);
    ASSERT_TRUE(framebuffer_) << error;
    auto out = compileText(singleShaderConfig(
        R"("shader": "basic", "properties": {"color": [255, 255, 255]})", "", "[]", GetParam()));
    bundle_ = out.bundle;
  }

  GLuint build(const std::string& name) {
    const bundle::Program* p = findProgram(bundle_, name);
    EXPECT_NE(p, nullptr) << name;
    if (!p) return 0;
    gles::ProgramBuild built = gles::buildProgram(p->vertexSource, p->fragmentSource);
    EXPECT_TRUE(built.ok) << built.log;
    glUseProgram(built.program);
    std::array<float, 16> identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glUniformMatrix4fv(glGetUniformLocation(built.program, "uModelView"), 1, GL_FALSE,
                       identity.data());
    glUniformMatrix4fv(glGetUniformLocation(built.program, "uProj"), 1, GL_FALSE,
                       projection(GetParam()).data());
    glUniform4f(glGetUniformLocation(built.program, "uFrame"), 0, 0, -kDistance, 2);
    return built.program;
  }

  void clear() {
    framebuffer_->bind();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // Red channel at pixel (x, y) counted from the top left.
  int red(const std::vector<std::uint8_t>& rgba, int x, int y) { return rgba[(y * kSize + x) * 4]; }

  std::optional<gles::HeadlessContext> context_;
  std::optional<gles::Framebuffer> framebuffer_;
  bundle::Bundle bundle_;
};

TEST_P(ImpostorRender, AtomSilhouetteMatchesTheExactSphere) {
  GLuint program = build("atom.s");
  clear();
  const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, corners);
  glVertexAttrib4f(1, 0, 0, -kDistance, 2);  // one sphere: centre, radius 2
  glVertexAttrib4f(2, 1, 1, 1, 1);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  auto rgba = framebuffer_->readPixelsRgba8();
  // Projected silhouette radius in pixels.
  float radius = GetParam() ? 2 / kOrthoHalf * kSize / 2
                            : std::tan(std::asin(2 / kDistance)) / kTanHalfFov * kSize / 2;
  int c = kSize / 2;
  EXPECT_GT(red(rgba, c, c), 200) << "lit from the viewer's side";
  for (int dx : {-1, 1}) {
    EXPECT_GT(red(rgba, c + dx * static_cast<int>(radius - 1.5f), c), 0) << "inside, dx " << dx;
    EXPECT_EQ(red(rgba, c + dx * static_cast<int>(radius + 1.5f), c), 0) << "outside, dx " << dx;
    EXPECT_GT(red(rgba, c, c + dx * static_cast<int>(radius - 1.5f)), 0) << "inside, dy " << dx;
    EXPECT_EQ(red(rgba, c, c + dx * static_cast<int>(radius + 1.5f)), 0) << "outside, dy " << dx;
  }
  EXPECT_EQ(red(rgba, 1, 1), 0);
  glDeleteProgram(program);
}

TEST_P(ImpostorRender, BondIsACylinderBetweenItsEnds) {
  GLuint program = build("connector.s");
  clear();
  std::vector<float> corners;
  std::vector<std::uint16_t> indices;
  for (int i = 0; i < 8; ++i) {
    corners.push_back(i & 1 ? 1.f : -1.f);
    corners.push_back(i & 2 ? 1.f : -1.f);
    corners.push_back(i & 4 ? 1.f : -1.f);
  }
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces)
    for (int k : {0, 1, 2, 0, 2, 3}) indices.push_back(static_cast<std::uint16_t>(f[k]));
  glDisable(GL_CULL_FACE);  // winding of the box does not matter for coverage
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, corners.data());
  glVertexAttrib4f(1, -2, 0, -kDistance, 0.5f);  // end A, radius 0.5
  glVertexAttrib3f(2, 2, 0, -kDistance);         // end B
  glVertexAttrib4f(3, 1, 1, 1, 1);
  glVertexAttrib4f(4, 1, 1, 1, 1);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_SHORT,
                 indices.data());
  auto rgba = framebuffer_->readPixelsRgba8();
  float scale = GetParam() ? kSize / 2 / kOrthoHalf : kSize / 2 / (kTanHalfFov * kDistance);
  int c = kSize / 2;
  EXPECT_GT(red(rgba, c, c), 150);
  EXPECT_GT(red(rgba, c + static_cast<int>(1.5f * scale), c), 0) << "along the axis";
  EXPECT_EQ(red(rgba, c + static_cast<int>(2.4f * scale), c), 0) << "beyond end B";
  EXPECT_EQ(red(rgba, c, c + static_cast<int>(0.5f * scale + 1.5f)), 0) << "beyond the radius";
  EXPECT_GT(red(rgba, c, c + static_cast<int>(0.5f * scale - 1.5f)), 0) << "inside the radius";
  glDeleteProgram(program);
}

INSTANTIATE_TEST_SUITE_P(Projections, ImpostorRender, ::testing::Values(false, true),
                         [](const auto& param) {
                           return param.param ? "Orthographic" : "Perspective";
                         });

}  // namespace
}  // namespace jcf::testing
