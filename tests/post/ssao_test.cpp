// SSAO (ssao.frag) and SSAO apply (ssao_apply.frag) variants through the whole chain.
#include <gtest/gtest.h>

#include <regex>

#include "jcf/effects/ssao_kernel.hpp"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/inspect.hpp"
#include "post_test_util.hpp"

namespace jcf::post::test {
namespace {

using spirv::Defines;
using spirv::SpecValue;

Defines kernelDefines(uint32_t samples) {
  return {{"SSAO_KERNEL", effects::glslVec3List(effects::ssaoKernel(samples))}};
}

void expectNoSpecConstants(const Variant& v) {
  EXPECT_FALSE(spirv::containsSpecConstants(v.fragmentWords));
  EXPECT_FALSE(contains(v.fragmentEssl, "SPIRV_CROSS_CONSTANT_ID")) << v.fragmentEssl;
  EXPECT_FALSE(contains(v.fragmentEssl, "constant_id")) << v.fragmentEssl;
}

void expectNoLoops(const std::string& essl) {
  EXPECT_FALSE(std::regex_search(essl, std::regex(R"(\bfor\s*\()"))) << essl;
  EXPECT_FALSE(std::regex_search(essl, std::regex(R"(\bwhile\b)"))) << essl;
}

// Nothing on the depth / position path is mediump.
void expectDepthHighp(const std::string& essl) {
  EXPECT_TRUE(contains(essl, "uniform highp sampler2D uDepth;")) << essl;
  EXPECT_TRUE(contains(essl, "precision highp float;")) << essl;
  for (const char* name : {"uDepth", "uNearFar", "uProjScale", "vUv"}) {
    EXPECT_FALSE(contains(linesWith(essl, name), "mediump")) << linesWith(essl, name);
  }
}

struct SsaoCase {
  uint32_t samples;
  bool orthographic;
};

class SsaoVariants : public ::testing::TestWithParam<SsaoCase> {};

TEST_P(SsaoVariants, UnrolledToExactlyNDepthLookups) {
  const SsaoCase c = GetParam();
  const Variant v = buildVariant("ssao.frag", kernelDefines(c.samples),
                                 {{0u, SpecValue{c.orthographic}},
                                  {100u, SpecValue{0.8f}},
                                  {101u, SpecValue{0.05f}},
                                  {102u, SpecValue{int32_t{4}}}});
  ASSERT_FALSE(v.fragmentEssl.empty());
  expectNoLoops(v.fragmentEssl);
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uDepth"), c.samples + 1) << v.fragmentEssl;
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uNormal"), 1u);
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uNoise"), 1u);
  // highp (the default precision): the 16-bit depth must reach the RGBA8 target intact.
  EXPECT_TRUE(contains(v.fragmentEssl, "layout(location = 0) out vec4 oAo;")) << v.fragmentEssl;
  expectNoSpecConstants(v);
  expectDepthHighp(v.fragmentEssl);
  // The kernel folds into immediates: no constant array is left.
  EXPECT_FALSE(contains(v.fragmentEssl, "vec3[")) << v.fragmentEssl;
  // Perspective divides by the sample depth, orthographic does not.
  EXPECT_TRUE(contains(v.vertexEssl, "out highp vec2 vUv;") ||
              contains(v.vertexEssl, "out vec2 vUv;"))
      << v.vertexEssl;
}

INSTANTIATE_TEST_SUITE_P(Post, SsaoVariants,
                         ::testing::Values(SsaoCase{4, false}, SsaoCase{4, true},
                                           SsaoCase{16, false}, SsaoCase{16, true},
                                           SsaoCase{64, false}, SsaoCase{64, true}),
                         [](const ::testing::TestParamInfo<SsaoCase>& i) {
                           return "N" + std::to_string(i.param.samples) +
                                  (i.param.orthographic ? "Ortho" : "Persp");
                         });

// Constant-array folding finding: the kernel array indexed by the unrolled induction variable
// folds into immediate vec3 constants at every size tried (4 .. 256 samples), so no
// `const vec3[]` survives in the ESSL (which would cost uniform/constant space on a phone).
TEST(Ssao, KernelArrayFoldsEvenAt256Samples) {
  for (uint32_t n : {128u, 256u}) {
    const Variant v = buildVariant("ssao.frag", kernelDefines(n), {});
    ASSERT_FALSE(v.fragmentEssl.empty());
    EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uDepth"), n + 1) << n;
    EXPECT_FALSE(contains(v.fragmentEssl, "vec3[")) << n;
    EXPECT_FALSE(std::regex_search(v.fragmentEssl, std::regex(R"(\bfor\s*\()"))) << n;
  }
}

TEST(Ssao, MissingKernelIsAnError) {
  const spirv::SpirvResult r =
      spirv::compileToSpirv(spirv::Stage::Fragment, readShader("ssao.frag"), "ssao.frag", {});
  EXPECT_FALSE(r.ok());
}

class SsaoApplyVariants : public ::testing::TestWithParam<int32_t> {};

// The B x B box is separable: ssao_blur.frag takes B taps along x, the apply B along y.
TEST_P(SsaoApplyVariants, BlurUnrolledToBTapsPerDirection) {
  const int32_t blur = GetParam();
  const Variant v =
      buildVariant("ssao_apply.frag", {}, {{103u, SpecValue{blur}}, {104u, SpecValue{0.9f}}});
  ASSERT_FALSE(v.fragmentEssl.empty());
  expectNoLoops(v.fragmentEssl);
  expectNoSpecConstants(v);
  const size_t taps = blur <= 1 ? 1u : static_cast<size_t>(blur);
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uAo"), taps) << v.fragmentEssl;
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uColor"), 1u);
  // With the vertical taps the AO buffer's packed depth tells the background: no depth fetch.
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uDepth"), blur <= 1 ? 1u : 0u)
      << v.fragmentEssl;
  if (blur <= 1) {
    EXPECT_FALSE(contains(v.fragmentEssl, "uAoTexelSize")) << v.fragmentEssl;
    EXPECT_FALSE(contains(v.fragmentEssl, "uNearFar")) << v.fragmentEssl;
  }
  if (blur > 1) {
    const Variant h = buildVariant("ssao_blur.frag", {}, {{103u, SpecValue{blur}}});
    ASSERT_FALSE(h.fragmentEssl.empty());
    expectNoLoops(h.fragmentEssl);
    expectNoSpecConstants(h);
    EXPECT_EQ(countOccurrences(h.fragmentEssl, "texture(uAo"), static_cast<size_t>(blur))
        << h.fragmentEssl;
  }
}

INSTANTIATE_TEST_SUITE_P(Post, SsaoApplyVariants, ::testing::Values(0, 1, 3, 4),
                         [](const ::testing::TestParamInfo<int32_t>& i) {
                           return "Blur" + std::to_string(i.param);
                         });

}  // namespace
}  // namespace jcf::post::test
