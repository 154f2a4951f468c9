// CPU mirror of the shaders' depth maths (linearViewDepth / viewPosition / projectToUv of
// ssao.frag) against a real GL projection, for both projections; and the shared helper text.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "post_test_util.hpp"

namespace jcf::post::test {
namespace {

struct Camera {
  bool ortho;
  double n, f;
  double sx, sy;  // uProjScale
};

struct V3 {
  double x, y, z;
};

// GL projection of view point p to (uv, window depth d), glDepthRange(0,1).
std::array<double, 3> glProject(const Camera& c, const V3& p) {
  double ndcX, ndcY, ndcZ;
  if (c.ortho) {
    ndcX = p.x / c.sx;
    ndcY = p.y / c.sy;
    ndcZ = (-2.0 / (c.f - c.n)) * p.z - (c.f + c.n) / (c.f - c.n);
  } else {
    const double w = -p.z;
    ndcX = p.x / (c.sx * w);
    ndcY = p.y / (c.sy * w);
    ndcZ = ((-(c.f + c.n) / (c.f - c.n)) * p.z - 2.0 * c.f * c.n / (c.f - c.n)) / w;
  }
  return {ndcX * 0.5 + 0.5, ndcY * 0.5 + 0.5, ndcZ * 0.5 + 0.5};
}

// Mirrors of the GLSL (fp32, like highp).
float linearViewDepth(const Camera& c, float d) {
  const auto n = static_cast<float>(c.n);
  const auto f = static_cast<float>(c.f);
  return c.ortho ? n + d * (f - n) : (n * f) / (f - d * (f - n));
}
std::array<float, 3> viewPosition(const Camera& c, float u, float v, float z) {
  const float nx = u * 2.0f - 1.0f;
  const float ny = v * 2.0f - 1.0f;
  const auto sx = static_cast<float>(c.sx);
  const auto sy = static_cast<float>(c.sy);
  return c.ortho ? std::array<float, 3>{nx * sx, ny * sy, -z}
                 : std::array<float, 3>{nx * sx * z, ny * sy * z, -z};
}
std::array<float, 2> projectToUv(const Camera& c, const std::array<float, 3>& p) {
  const auto sx = static_cast<float>(c.sx);
  const auto sy = static_cast<float>(c.sy);
  const float w = c.ortho ? 1.0f : std::max(-p[2], static_cast<float>(c.n));
  return {p[0] / (sx * w) * 0.5f + 0.5f, p[1] / (sy * w) * 0.5f + 0.5f};
}

class Reconstruct : public ::testing::TestWithParam<bool> {};

TEST_P(Reconstruct, ViewPositionFromWindowDepthRoundTrips) {
  const bool ortho = GetParam();
  const Camera c{ortho, 1.0, 1000.0, ortho ? 40.0 : 0.41421356 * 1.5, ortho ? 30.0 : 0.41421356};
  for (const V3 p : {V3{0.0, 0.0, -1.5}, V3{2.0, -1.0, -10.0}, V3{-7.5, 3.0, -100.0},
                     V3{12.0, 9.0, -60.0}, V3{0.3, 0.2, -999.0}}) {
    const std::array<double, 3> w = glProject(c, p);
    const auto d = static_cast<float>(w[2]);  // a 24-bit depth buffer is coarser still
    const float z = linearViewDepth(c, d);
    const std::array<float, 3> q =
        viewPosition(c, static_cast<float>(w[0]), static_cast<float>(w[1]), z);
    // Perspective: dz = z^2 / n * dd, and fp32 d near 1 is spaced 6e-8 (4 ulps allowed).
    const double tol = (ortho ? 0.0 : 4.0 * 6e-8 * p.z * p.z / c.n) + 1e-5 * -p.z;
    EXPECT_NEAR(q[2], p.z, tol) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(q[0], p.x, 1e-3 * std::max(1.0, std::fabs(p.x)) + std::fabs(q[2] - p.z));
    EXPECT_NEAR(q[1], p.y, 1e-3 * std::max(1.0, std::fabs(p.y)) + std::fabs(q[2] - p.z));
    const std::array<float, 2> uv = projectToUv(c, q);
    EXPECT_NEAR(uv[0], w[0], 1e-5);
    EXPECT_NEAR(uv[1], w[1], 1e-5);
  }
  EXPECT_FLOAT_EQ(linearViewDepth(c, 0.0f), 1.0f);
  EXPECT_FLOAT_EQ(linearViewDepth(c, 1.0f), 1000.0f);
}

INSTANTIATE_TEST_SUITE_P(Post, Reconstruct, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return std::string(i.param ? "Ortho" : "Persp");
                         });

std::string sharedHelpers(const std::string& source, const std::string& what = "depth helpers") {
  const std::string begin = "// --- shared " + what;
  const std::string end = "// --- end shared " + what + " ---";
  const size_t b = source.find(begin);
  const size_t e = source.find(end);
  if (b == std::string::npos || e == std::string::npos) return {};
  return source.substr(b, e - b);
}

TEST(SharedHelpers, IdenticalInEveryDepthShader) {
  const std::string ref = sharedHelpers(readShader("ssao.frag"));
  ASSERT_FALSE(ref.empty());
  EXPECT_TRUE(contains(ref, "n * f) / (f - d * (f - n))"));
  EXPECT_TRUE(contains(ref, "n + d * (f - n)"));
  for (const char* file : {"dof_separate.frag", "dof_compose.frag"}) {
    EXPECT_EQ(sharedHelpers(readShader(file)), ref) << file;
  }
}

// The vertex stages decode the per-instance colours with one text.
TEST(SharedHelpers, SrgbDecodeIdenticalInBothVertexShaders) {
  const std::string ref = sharedHelpers(readShader("../surface/atom.vert"), "srgb decode");
  ASSERT_FALSE(ref.empty());
  EXPECT_TRUE(contains(ref, "pow((c + 0.055) / 1.055, vec3(2.4))"));
  EXPECT_EQ(sharedHelpers(readShader("../surface/connector.vert"), "srgb decode"), ref);
}

// Every pass that can write the output encodes with one text (surface.frag, the SSAO apply, the
// DoF compose and the present pass).
TEST(SharedHelpers, SrgbEncodeIdenticalInEveryPassThatWritesColour) {
  const std::string ref = sharedHelpers(readShader("../surface/surface.frag"), "srgb encode");
  ASSERT_FALSE(ref.empty());
  EXPECT_TRUE(contains(ref, "const bool LINEAR_OUTPUT"));
  EXPECT_TRUE(contains(ref, "inversesqrt(inversesqrt(max(x, 0.0031308)))"));
  for (const char* file : {"ssao_apply.frag", "dof_compose.frag", "present.frag"})
    EXPECT_EQ(sharedHelpers(readShader(file), "srgb encode"), ref) << file;
}

// dof_compose.frag with DOF_SSAO_APPLY darkens by the same text as ssao_apply.frag.
TEST(SharedHelpers, SsaoApplyIdenticalInTheDofCompose) {
  const std::string ref = sharedHelpers(readShader("ssao_apply.frag"), "ssao apply");
  ASSERT_FALSE(ref.empty());
  EXPECT_TRUE(contains(ref, "colour * clamp(1.0 - SSAO_INTENSITY * ao, 0.0, 1.0)"));
  EXPECT_EQ(sharedHelpers(readShader("dof_compose.frag"), "ssao apply"), ref);
}

}  // namespace
}  // namespace jcf::post::test
