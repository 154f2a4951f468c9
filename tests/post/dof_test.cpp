// DoF (dof_separate.frag, dof_blur.frag, dof_compose.frag) variants through the whole chain.
#include <gtest/gtest.h>

#include <array>
#include <regex>

#include "jcf/effects/gaussian.hpp"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/inspect.hpp"
#include "post_test_util.hpp"

namespace jcf::post::test {
namespace {

using spirv::Defines;
using spirv::SpecValue;
using SpecMap = std::map<uint32_t, SpecValue>;

struct Layers {
  std::array<float, 4> tr;
  bool hasNear() const { return tr[1] > 0.0f; }  // TR0 <= TR1, so TR1 == 0 means both 0
  bool hasFar() const { return tr[2] < 1.0f; }   // TR2 <= TR3, so TR2 == 1 means both 1
};

// What the planner passes (README, "DoF"): layer defines + the spec constants the shader has.
Defines layerDefines(const Layers& l) {
  return {{"DOF_HAS_NEAR", l.hasNear() ? "1" : "0"}, {"DOF_HAS_FAR", l.hasFar() ? "1" : "0"}};
}

SpecMap borderSpec(const Layers& l, bool orthographic) {
  SpecMap m{{0u, SpecValue{orthographic}}};
  if (l.hasNear()) {
    m[110u] = SpecValue{l.tr[0]};
    m[111u] = SpecValue{l.tr[1]};
  }
  if (l.hasFar()) {
    m[112u] = SpecValue{l.tr[2]};
    m[113u] = SpecValue{l.tr[3]};
  }
  return m;
}

void expectClean(const Variant& v) {
  EXPECT_FALSE(spirv::containsSpecConstants(v.fragmentWords));
  EXPECT_FALSE(contains(v.fragmentEssl, "SPIRV_CROSS_CONSTANT_ID")) << v.fragmentEssl;
  EXPECT_FALSE(std::regex_search(v.fragmentEssl, std::regex(R"(\bfor\s*\()"))) << v.fragmentEssl;
  EXPECT_FALSE(std::regex_search(v.fragmentEssl, std::regex(R"(\bwhile\b)"))) << v.fragmentEssl;
}

void expectLayerInterface(const Variant& v, const Layers& l, std::string_view nearSampler,
                          std::string_view farSampler) {
  const std::string& e = v.fragmentEssl;
  if (l.hasNear()) {
    // The near layer and its complement, blurred alike; far after them.
    EXPECT_TRUE(contains(e, "layout(location = 0) out mediump vec4 oNear;")) << e;
    EXPECT_TRUE(contains(e, "layout(location = 1) out mediump vec4 oBehind;")) << e;
    EXPECT_EQ(contains(e, "layout(location = 2) out mediump vec4 oFar;"), l.hasFar()) << e;
  } else {
    EXPECT_FALSE(contains(e, "oNear")) << e;
    EXPECT_FALSE(contains(e, "oBehind")) << e;
    EXPECT_FALSE(contains(e, "location = 1")) << e;
    EXPECT_TRUE(contains(e, "layout(location = 0) out mediump vec4 oFar;")) << e;
  }
  if (!nearSampler.empty()) {
    EXPECT_EQ(contains(e, nearSampler), l.hasNear()) << e;
  }
  if (!farSampler.empty()) {
    EXPECT_EQ(contains(e, farSampler), l.hasFar()) << e;
  }
}

void expectDepthHighp(const std::string& essl) {
  EXPECT_TRUE(contains(essl, "uniform highp sampler2D uDepth;")) << essl;
  EXPECT_TRUE(contains(essl, "precision highp float;")) << essl;
  for (const char* name : {"uDepth", "uNearFar"}) {
    EXPECT_FALSE(contains(linesWith(essl, name), "mediump")) << linesWith(essl, name);
  }
}

struct DofCase {
  Layers layers;
  bool orthographic;
  const char* name;
};

class DofVariants : public ::testing::TestWithParam<DofCase> {};

TEST_P(DofVariants, Separate) {
  const DofCase c = GetParam();
  const Variant v = buildVariant("dof_separate.frag", layerDefines(c.layers),
                                 borderSpec(c.layers, c.orthographic));
  ASSERT_FALSE(v.fragmentEssl.empty());
  expectClean(v);
  expectDepthHighp(v.fragmentEssl);
  expectLayerInterface(v, c.layers, "", "");
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uDepth"), 1u);
  EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uColor"), 1u);
}

TEST_P(DofVariants, BlurBothDirections) {
  const DofCase c = GetParam();
  const std::vector<effects::BlurTap> nearTaps = effects::gaussianTaps(3.0f, true);
  const std::vector<effects::BlurTap> farTaps = effects::gaussianTaps(1.5f, false);
  Defines defines = layerDefines(c.layers);
  if (c.layers.hasNear()) defines.emplace_back("DOF_NEAR_TAPS", effects::glslTapList(nearTaps));
  if (c.layers.hasFar()) defines.emplace_back("DOF_FAR_TAPS", effects::glslTapList(farTaps));
  for (bool vertical : {false, true}) {
    const Variant v = buildVariant("dof_blur.frag", defines, {{114u, SpecValue{vertical}}});
    ASSERT_FALSE(v.fragmentEssl.empty());
    expectClean(v);
    expectLayerInterface(v, c.layers, "sampler2D uNear;", "sampler2D uFar;");
    const size_t nearFetches = c.layers.hasNear() ? 2 * nearTaps.size() - 1 : 0;
    const size_t farFetches = c.layers.hasFar() ? 2 * farTaps.size() - 1 : 0;
    EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uNear"), nearFetches) << v.fragmentEssl;
    EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uBehind"), nearFetches) << v.fragmentEssl;
    EXPECT_EQ(countOccurrences(v.fragmentEssl, "texture(uFar"), farFetches) << v.fragmentEssl;
    EXPECT_FALSE(contains(v.fragmentEssl, "vec2[")) << v.fragmentEssl;  // taps folded
    // Only the blur direction's texel size component is read.
    EXPECT_TRUE(contains(v.fragmentEssl, vertical ? "uTexelSize.y" : "uTexelSize.x"))
        << v.fragmentEssl;
    EXPECT_FALSE(contains(v.fragmentEssl, vertical ? "uTexelSize.x" : "uTexelSize.y"))
        << v.fragmentEssl;
  }
}

TEST_P(DofVariants, Compose) {
  const DofCase c = GetParam();
  const Variant v = buildVariant("dof_compose.frag", layerDefines(c.layers),
                                 borderSpec(c.layers, c.orthographic));
  ASSERT_FALSE(v.fragmentEssl.empty());
  expectClean(v);
  expectDepthHighp(v.fragmentEssl);
  const std::string& e = v.fragmentEssl;
  EXPECT_TRUE(contains(e, "layout(location = 0) out mediump vec4 oColor;")) << e;
  EXPECT_FALSE(contains(e, "location = 1")) << e;
  EXPECT_EQ(contains(e, "sampler2D uNear;"), c.layers.hasNear()) << e;
  EXPECT_EQ(contains(e, "sampler2D uBehind;"), c.layers.hasNear()) << e;
  EXPECT_EQ(contains(e, "sampler2D uFar;"), c.layers.hasFar()) << e;
  // Zero-width transitions are folded away: no division by (TR1 - TR0) == 0 etc.
  EXPECT_FALSE(contains(e, "/ 0.0")) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Post, DofVariants,
    ::testing::Values(DofCase{{{0.0f, 0.0f, 0.7f, 0.9f}}, false, "Paper_0_0_07_09_Persp"},
                      DofCase{{{0.0f, 0.0f, 0.7f, 0.9f}}, true, "Paper_0_0_07_09_Ortho"},
                      DofCase{{{0.1f, 0.2f, 0.6f, 0.8f}}, false, "Five_01_02_06_08_Persp"},
                      DofCase{{{0.1f, 0.2f, 0.6f, 0.8f}}, true, "Five_01_02_06_08_Ortho"},
                      DofCase{{{0.3f, 0.3f, 0.3f, 0.3f}}, false, "ZeroWidth_03_Persp"},
                      DofCase{{{0.3f, 0.3f, 0.3f, 0.3f}}, true, "ZeroWidth_03_Ortho"},
                      DofCase{{{0.1f, 0.2f, 1.0f, 1.0f}}, false, "NearOnly_01_02_1_1_Persp"}),
    [](const ::testing::TestParamInfo<DofCase>& i) { return std::string(i.param.name); });

TEST(Dof, NoLayerAtAllIsACompileError) {
  for (const char* file : {"dof_separate.frag", "dof_blur.frag", "dof_compose.frag"}) {
    const spirv::SpirvResult r =
        spirv::compileToSpirv(spirv::Stage::Fragment, readShader(file), file,
                              {{"DOF_HAS_NEAR", "0"}, {"DOF_HAS_FAR", "0"}});
    EXPECT_FALSE(r.ok()) << file;
  }
}

}  // namespace
}  // namespace jcf::post::test
