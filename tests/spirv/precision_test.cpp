#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "jcf/spirv/inspect.hpp"
#include "jcf/spirv/reflect.hpp"
#include "jcf/spirv/specialize.hpp"
#include "test_util.hpp"

namespace jcf::spirv {
namespace {

using test::contains;
using test::countOccurrences;

// Counts texture samples in |words|, and how many of them are RelaxedPrecision.
std::pair<size_t, size_t> samples(const Words& words) {
  const std::string text = disassemble(words);
  std::set<std::string> relaxed;
  const std::regex deco(R"(OpDecorate (%\w+) RelaxedPrecision)");
  const std::regex sample(R"((%\w+) = OpImageSample\w+)");
  std::istringstream lines(text);
  size_t total = 0;
  size_t relaxedCount = 0;
  std::vector<std::string> sampleIds;
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, deco)) relaxed.insert(m[1]);
    if (std::regex_search(line, m, sample)) sampleIds.push_back(m[1]);
  }
  for (const std::string& id : sampleIds) {
    ++total;
    if (relaxed.count(id) != 0) ++relaxedCount;
  }
  return {total, relaxedCount};
}

constexpr const char* kDepthAndColour = R"(#version 310 es
precision highp float;
uniform highp sampler2D uDepth;
uniform mediump sampler2D uColor;
uniform mat4 uInvProj;
in vec2 uv;
layout(location = 0) out vec4 fragColor;
void main() {
  highp float d = texture(uDepth, uv).r;
  highp vec4 p = uInvProj * vec4(uv * 2.0 - 1.0, d * 2.0 - 1.0, 1.0);
  highp vec3 viewPos = p.xyz / p.w;
  mediump vec3 col = texture(uColor, uv).rgb;
  mediump vec3 toned = col / (col + vec3(1.0));
  fragColor = vec4(toned, -viewPos.z);
}
)";

TEST(Precision, MediumpColourStaysMediumpHighpPositionStaysHighp) {
  SpirvResult s = specialize(test::compileOk(Stage::Fragment, kDepthAndColour), {});
  ASSERT_TRUE(s.ok()) << formatDiagnostics(s.diagnostics);
  const std::string essl = test::emitChecked(s.value, Stage::Fragment);
  EXPECT_TRUE(contains(essl, "precision highp float;")) << essl;
  EXPECT_TRUE(contains(essl, "uniform highp sampler2D uDepth;")) << essl;  // not lowp default
  EXPECT_TRUE(contains(essl, "uniform mediump sampler2D uColor;")) << essl;
  // The colour temp (used twice, so SPIRV-Cross declares it) is mediump.
  EXPECT_TRUE(std::regex_search(essl, std::regex(R"(mediump vec3 \w+ = texture\(uColor)"))) << essl;
  // Nothing on the depth/position path is mediump.
  std::istringstream lines(essl);
  for (std::string line; std::getline(lines, line);) {
    if (contains(line, "uInvProj") || contains(line, "uDepth")) {
      EXPECT_FALSE(contains(line, "mediump")) << line;
    }
  }
  EXPECT_EQ(samples(s.value), (std::pair<size_t, size_t>{2u, 1u}));
  // Reflection agrees.
  Result<Reflection> r = reflect(s.value);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.value.inputs.at(0).relaxedPrecision);  // uv stays highp
}

constexpr const char* kUnrolledAo = R"(#version 310 es
#extension GL_EXT_control_flow_attributes : require
precision highp float;
layout(constant_id = 0) const int N = 4;
uniform highp sampler2D uDepth;
uniform mediump sampler2D uColor;
uniform vec2 offs[8];
in vec2 uv;
layout(location = 0) out vec4 fragColor;
void main() {
  highp float d = texture(uDepth, uv).r;
  mediump float ao = 0.0;
  [[unroll]] for (int i = 0; i < N; ++i) {
    mediump float s = texture(uColor, uv + offs[i]).a;
    ao += s * 0.25;
  }
  fragColor = vec4(vec3(ao), d);
}
)";

// SPIRV-Tools 2023.1's unroller drops RelaxedPrecision on the copies
// (upstream #5902) and its fold rules create Fma without it. specialize()
// restores it on samples, loads and data movement (safe: their precision is
// the sampler's / the input's). Arithmetic in the copies is NOT restored and
// stays highp (known limitation, safe direction: costs speed, never
// precision): the ESSL shows hp_copy_/mp_copy_ conversions around it.
TEST(Precision, UnrolledCopiesKeepMediump) {
  for (int32_t n : {4, 7}) {
    SpirvResult s = specialize(test::compileOk(Stage::Fragment, kUnrolledAo), {{0u, SpecValue{n}}});
    ASSERT_TRUE(s.ok()) << formatDiagnostics(s.diagnostics);
    const auto [total, relaxed] = samples(s.value);
    EXPECT_EQ(total, static_cast<size_t>(n) + 1u);
    EXPECT_EQ(relaxed, static_cast<size_t>(n)) << disassemble(s.value);  // all but uDepth
    const std::string essl = test::emitChecked(s.value, Stage::Fragment);
    // Known limitation (see above): the accumulation in the copies is highp.
    // If this starts failing, precision handling improved: update README.
    EXPECT_TRUE(contains(essl, "hp_copy")) << essl;
    EXPECT_EQ(countOccurrences(essl, "texture(uColor"), static_cast<size_t>(n)) << essl;
    EXPECT_FALSE(contains(essl, "for (")) << essl;
    // The highp depth sample is never relaxed.
    EXPECT_TRUE(contains(essl, "uniform highp sampler2D uDepth;")) << essl;
  }
}

// A highp operation inside the unrolled body, fed only by mediump values,
// must stay highp in every copy (the source converted to highp on purpose).
TEST(Precision, HighpConversionInUnrolledBodyStaysHighp) {
  const char* src = R"(#version 310 es
#extension GL_EXT_control_flow_attributes : require
precision highp float;
uniform mediump sampler2D uColor;
uniform vec2 offs[8];
in vec2 uv;
layout(location = 0) out vec4 fragColor;
void main() {
  highp float acc = 0.0;
  [[unroll]] for (int i = 0; i < 3; ++i) {
    mediump float s = texture(uColor, uv + offs[i]).a;
    highp float hs = s;
    acc += hs * hs;
  }
  fragColor = vec4(acc);
}
)";
  SpirvResult s = specialize(test::compileOk(Stage::Fragment, src), {});
  ASSERT_TRUE(s.ok()) << formatDiagnostics(s.diagnostics);
  const std::string text = disassemble(s.value);
  // Every float multiply/add/fma result must be highp (not decorated).
  const std::regex arith(R"((%\w+) = (OpFMul|OpFAdd|OpExtInst %float %\w+ Fma))");
  std::set<std::string> relaxed;
  const std::regex deco(R"(OpDecorate (%\w+) RelaxedPrecision)");
  for (std::sregex_iterator it(text.begin(), text.end(), deco), end; it != end; ++it) {
    relaxed.insert((*it)[1]);
  }
  size_t arithmetic = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), arith), end; it != end; ++it) {
    ++arithmetic;
    EXPECT_EQ(relaxed.count((*it)[1]), 0u) << (*it)[0] << "\n" << text;
  }
  EXPECT_GE(arithmetic, 3u) << text;
  test::emitChecked(s.value, Stage::Fragment);
}

}  // namespace
}  // namespace jcf::spirv
