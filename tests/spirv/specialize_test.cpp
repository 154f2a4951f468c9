#include "jcf/spirv/specialize.hpp"

#include <gtest/gtest.h>

#include "jcf/spirv/inspect.hpp"
#include "test_util.hpp"

namespace jcf::spirv {
namespace {

using test::contains;
using test::countOccurrences;

std::string specializeAndEmit(const char* source, const std::map<uint32_t, SpecValue>& values,
                              Words* wordsOut = nullptr) {
  const Words w = test::compileOk(Stage::Fragment, source);
  SpirvResult s = specialize(w, values);
  EXPECT_TRUE(s.ok()) << formatDiagnostics(s.diagnostics);
  EXPECT_FALSE(containsSpecConstants(s.value));
  if (wordsOut != nullptr) *wordsOut = s.value;
  return test::emitChecked(s.value, Stage::Fragment);
}

constexpr const char* kOutline = R"(#version 310 es
precision highp float;
layout(constant_id = 0) const bool OUTLINE = false;
uniform vec4 outlineColor;
in mediump vec4 vColor;
layout(location = 0) out vec4 fragColor;
void main() {
  vec4 c = vColor;
  if (OUTLINE) {
    c = mix(c, outlineColor, 0.75);
  }
  fragColor = c;
}
)";

TEST(Specialize, BoolFalseRemovesBranchAndItsUniform) {
  const std::string essl = specializeAndEmit(kOutline, {{0u, SpecValue{false}}});
  EXPECT_FALSE(contains(essl, "if (")) << essl;
  EXPECT_FALSE(contains(essl, "outlineColor")) << essl;
  EXPECT_FALSE(contains(essl, "mix(")) << essl;
  EXPECT_FALSE(contains(essl, "OUTLINE")) << essl;
  EXPECT_FALSE(contains(essl, "SPIRV_CROSS_CONSTANT_ID")) << essl;
}

TEST(Specialize, BoolTrueKeepsBodyWithoutTheIf) {
  const std::string essl = specializeAndEmit(kOutline, {{0u, SpecValue{true}}});
  EXPECT_FALSE(contains(essl, "if (")) << essl;
  EXPECT_TRUE(contains(essl, "uniform vec4 outlineColor;")) << essl;
  EXPECT_TRUE(contains(essl, "mix(")) << essl;
  EXPECT_FALSE(contains(essl, "SPIRV_CROSS_CONSTANT_ID")) << essl;
}

TEST(Specialize, DefaultsAreFrozenWhenNoValueGiven) {
  // OUTLINE defaults to false: same as specializing false.
  EXPECT_EQ(specializeAndEmit(kOutline, {}), specializeAndEmit(kOutline, {{0u, SpecValue{false}}}));
}

constexpr const char* kToon = R"(#version 310 es
precision highp float;
layout(constant_id = 1) const int STEPS = 4;
in mediump vec4 vColor;
layout(location = 0) out vec4 fragColor;
void main() {
  float s = float(STEPS);
  bool quantize = STEPS > 0;
  vec3 x = vColor.rgb;
  fragColor = vec4(quantize ? floor(s * x) / s : x, 1.0);
}
)";

TEST(Specialize, IntConstantIsFoldedIntoLiterals) {
  Words words;
  const std::string essl = specializeAndEmit(kToon, {{1u, SpecValue{int32_t{8}}}}, &words);
  EXPECT_FALSE(containsSpecConstants(words));
  EXPECT_FALSE(contains(essl, "STEPS")) << essl;
  EXPECT_FALSE(contains(essl, "uniform")) << essl;
  EXPECT_FALSE(contains(essl, "const bool")) << essl;  // e.g. `const bool _46 = (8 > 0);`
  EXPECT_FALSE(contains(essl, "const int")) << essl;
  EXPECT_FALSE(contains(essl, "SPIRV_CROSS_CONSTANT_ID")) << essl;
  EXPECT_FALSE(contains(essl, "? ")) << essl;  // the select on STEPS > 0 folded away
  EXPECT_TRUE(contains(essl, "8.0")) << essl;
  EXPECT_TRUE(contains(essl, "floor(")) << essl;
}

TEST(Specialize, IntZeroTakesTheOtherSide) {
  const std::string essl = specializeAndEmit(kToon, {{1u, SpecValue{int32_t{0}}}});
  EXPECT_FALSE(contains(essl, "floor(")) << essl;
}

TEST(Specialize, UnsignedValueAcceptedForIntWhenRepresentable) {
  const Words w = test::compileOk(Stage::Fragment, kToon);
  EXPECT_TRUE(specialize(w, {{1u, SpecValue{uint32_t{3}}}}).ok());
  EXPECT_FALSE(specialize(w, {{1u, SpecValue{uint32_t{0x80000000u}}}}).ok());
}

constexpr const char* kBlur = R"(#version 310 es
#extension GL_EXT_control_flow_attributes : require
precision highp float;
layout(constant_id = 2) const int N = 8;
uniform sampler2D tex;
uniform vec2 offs[16];
in vec2 uv;
layout(location = 0) out vec4 fragColor;
void main() {
  float acc = 0.0;
  [[unroll]] for (int i = 0; i < N; ++i) acc += texture(tex, uv + offs[i]).r;
  fragColor = vec4(acc / float(N));
}
)";

TEST(Specialize, UnrollLoopMarkedUnroll) {
  for (int32_t n : {8, 3}) {
    const std::string essl = specializeAndEmit(kBlur, {{2u, SpecValue{n}}});
    EXPECT_FALSE(contains(essl, "for (")) << essl;
    EXPECT_FALSE(contains(essl, "while")) << essl;
    EXPECT_EQ(countOccurrences(essl, "texture("), static_cast<size_t>(n)) << essl;
  }
}

TEST(Specialize, LoopWithoutUnrollAttributeStaysALoop) {
  std::string src = kBlur;
  src.replace(src.find("[[unroll]] "), 11, "");
  const std::string essl = specializeAndEmit(src.c_str(), {{2u, SpecValue{int32_t{8}}}});
  EXPECT_TRUE(contains(essl, "for (") || contains(essl, "while")) << essl;
  EXPECT_EQ(countOccurrences(essl, "texture("), 1u) << essl;
}

constexpr const char* kGamma = R"(#version 310 es
precision highp float;
layout(constant_id = 3) const float GAMMA = 2.2;
in vec4 vColor;
layout(location = 0) out vec4 fragColor;
void main() {
  float x = vColor.r;
  float y = vColor.g;
  fragColor = vec4(pow(x, GAMMA), GAMMA == 1.0 ? y : pow(y, GAMMA), 0.0, 1.0);
}
)";

// Finding: SPIRV-Tools 2023.1 does NOT fold pow(x, 1.0) to x. If this test
// starts failing on the first expectation, the library learned to, and
// README.md must be updated.
TEST(Specialize, PowWithExponentOneIsNotFoldedButTheSelectIdiomIs) {
  const std::string one = specializeAndEmit(kGamma, {{3u, SpecValue{1.0f}}});
  EXPECT_EQ(countOccurrences(one, "pow("), 1u) << one;  // pow(x, 1.0) survives
  EXPECT_TRUE(contains(one, "pow(vColor.x, 1.0)")) << one;
  const std::string other = specializeAndEmit(kGamma, {{3u, SpecValue{2.2f}}});
  EXPECT_EQ(countOccurrences(other, "pow("), 2u) << other;
  EXPECT_FALSE(contains(other, "? ")) << other;
}

TEST(Specialize, UnknownConstantIdIsAnError) {
  const Words w = test::compileOk(Stage::Fragment, kOutline);
  SpirvResult r = specialize(w, {{0u, SpecValue{true}}, {7u, SpecValue{true}}});
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.value.empty());
  EXPECT_TRUE(contains(formatDiagnostics(r.diagnostics), "constant_id 7"))
      << formatDiagnostics(r.diagnostics);
}

TEST(Specialize, TypeMismatchIsAnError) {
  const Words w = test::compileOk(Stage::Fragment, kOutline);
  EXPECT_FALSE(specialize(w, {{0u, SpecValue{1.0f}}}).ok());
  const Words g = test::compileOk(Stage::Fragment, kGamma);
  EXPECT_FALSE(specialize(g, {{3u, SpecValue{int32_t{1}}}}).ok());
}

TEST(Specialize, AlreadySpecializedModuleRejectsIds) {
  const Words w = test::compileOk(Stage::Fragment, kOutline);
  SpirvResult once = specialize(w, {{0u, SpecValue{true}}});
  ASSERT_TRUE(once.ok());
  EXPECT_FALSE(specialize(once.value, {{0u, SpecValue{true}}}).ok());
  EXPECT_TRUE(specialize(once.value, {}).ok());
}

TEST(Specialize, BadInputIsAnErrorNotACrash) {
  EXPECT_FALSE(specialize({}, {}).ok());
  EXPECT_FALSE(specialize({0x07230203u, 0x00010000u, 0, 4, 0}, {}).ok());
  Words w = test::compileOk(Stage::Fragment, kOutline);
  w.resize(w.size() / 2);  // truncated module
  EXPECT_FALSE(specialize(w, {}).ok());
}

TEST(Specialize, IsDeterministic) {
  const Words w = test::compileOk(Stage::Fragment, kBlur);
  const std::map<uint32_t, SpecValue> values{{2u, SpecValue{int32_t{5}}}};
  SpirvResult a = specialize(w, values);
  SpirvResult b = specialize(w, values);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(emitEssl300(a.value, Stage::Fragment).value,
            emitEssl300(b.value, Stage::Fragment).value);
  // And compiling again from source gives the same words.
  EXPECT_EQ(test::compileOk(Stage::Fragment, kBlur), w);
}

}  // namespace
}  // namespace jcf::spirv
