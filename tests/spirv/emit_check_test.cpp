#include <gtest/gtest.h>

#include "jcf/spirv/check_essl.hpp"
#include "jcf/spirv/emit.hpp"
#include "test_util.hpp"

namespace jcf::spirv {
namespace {

using test::contains;

constexpr const char* kVertex = R"(#version 310 es
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec4 aColor;
uniform mat4 uMvp;
out mediump vec4 vColor;
void main() {
  vColor = aColor;
  gl_Position = uMvp * vec4(aPos, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 310 es
precision highp float;
uniform sampler2D tex;
layout(std140) uniform Params { vec4 tint; } params;
in mediump vec4 vColor;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vColor * texture(tex, vec2(0.5)) * params.tint; }
)";

TEST(Emit, VertexIsEssl300WithAttributeLocations) {
  const std::string essl =
      test::emitChecked(test::compileOk(Stage::Vertex, kVertex), Stage::Vertex);
  EXPECT_EQ(essl.rfind("#version 300 es\n", 0), 0u) << essl;
  EXPECT_TRUE(contains(essl, "layout(location = 0) in vec3 aPos;")) << essl;
  EXPECT_TRUE(contains(essl, "layout(location = 1) in vec4 aColor;")) << essl;
  EXPECT_TRUE(contains(essl, "out mediump vec4 vColor;")) << essl;  // by name, no location
  EXPECT_TRUE(contains(essl, "gl_Position")) << essl;
}

TEST(Emit, FragmentIsEssl300HighpDefaultNoBindings) {
  const std::string essl =
      test::emitChecked(test::compileOk(Stage::Fragment, kFragment), Stage::Fragment);
  EXPECT_TRUE(contains(essl, "precision highp float;")) << essl;
  EXPECT_TRUE(contains(essl, "layout(location = 0) out vec4 fragColor;")) << essl;
  EXPECT_TRUE(contains(essl, "in mediump vec4 vColor;")) << essl;
  EXPECT_FALSE(contains(essl, "binding")) << essl;  // ESSL 300 has no layout(binding)
  EXPECT_TRUE(contains(essl, "uniform Params")) << essl;
}

TEST(Emit, RejectsNonSpirv) {
  EXPECT_FALSE(emitEssl300({}, Stage::Fragment).ok());
  EXPECT_FALSE(emitEssl300({1, 2, 3, 4, 5, 6}, Stage::Fragment).ok());
  // A valid header followed by a truncated instruction.
  EXPECT_FALSE(
      emitEssl300({0x07230203u, 0x00010000u, 0, 10, 0, 0x00ff0011u}, Stage::Fragment).ok());
}

TEST(CheckEssl, AcceptsValidEssl300) {
  const char* ok =
      "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  EXPECT_FALSE(hasErrors(checkEssl300(Stage::Fragment, ok)));
}

TEST(CheckEssl, BrokenEsslFailsWithLineNumber) {
  const char* broken =
      "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n  c = vec4(1.0)\n}\n";
  const auto ds = checkEssl300(Stage::Fragment, broken, "broken.frag");
  ASSERT_TRUE(hasErrors(ds));
  EXPECT_EQ(ds.front().file, "broken.frag");
  EXPECT_EQ(ds.front().line, 6) << formatDiagnostics(ds);  // error reported at the '}'
}

TEST(CheckEssl, RejectsEs31OnlyFeatures) {
  // layout(binding) on a sampler needs ES 3.10: must not pass as ES 3.00.
  const char* es31 =
      "#version 300 es\nprecision highp float;\nlayout(binding = 0) uniform sampler2D t;\n"
      "out vec4 c;\nvoid main() { c = texture(t, vec2(0.0)); }\n";
  const auto ds = checkEssl300(Stage::Fragment, es31);
  ASSERT_TRUE(hasErrors(ds)) << "binding accepted in ES 3.00";
  EXPECT_EQ(ds.front().line, 3) << formatDiagnostics(ds);
}

TEST(CheckEssl, FragmentWithoutDefaultPrecisionFails) {
  const char* noPrecision = "#version 300 es\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  EXPECT_TRUE(hasErrors(checkEssl300(Stage::Fragment, noPrecision)));
}

TEST(CheckEssl, EmptyAndWrongVersionFail) {
  EXPECT_TRUE(hasErrors(checkEssl300(Stage::Vertex, "")));
  EXPECT_TRUE(hasErrors(checkEssl300(Stage::Vertex, "#version 310 es\nvoid main() {}\n")));
}

}  // namespace
}  // namespace jcf::spirv
