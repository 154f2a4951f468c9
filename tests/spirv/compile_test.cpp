#include "jcf/spirv/compile.hpp"

#include <gtest/gtest.h>

#include "jcf/spirv/inspect.hpp"
#include "test_util.hpp"

namespace jcf::spirv {
namespace {

constexpr const char* kFragment = R"(#version 310 es
precision highp float;
in vec2 vUv;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(vUv, 0.0, 1.0); }
)";

TEST(Compile, ValidFragmentGivesSpirv) {
  SpirvResult r = compileToSpirv(Stage::Fragment, kFragment, "ok.frag");
  ASSERT_TRUE(r.ok()) << formatDiagnostics(r.diagnostics);
  ASSERT_GT(r.value.size(), 5u);
  EXPECT_EQ(r.value[0], 0x07230203u);
  EXPECT_EQ(r.value[1], 0x00010000u) << "SPIR-V 1.0 expected";
}

TEST(Compile, BadSourceReportsFileAndLine) {
  const char* bad = "#version 310 es\nprecision highp float;\nvoid main() {\n  foo = 1.0;\n}\n";
  SpirvResult r = compileToSpirv(Stage::Fragment, bad, "bad.frag");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.value.empty());
  ASSERT_FALSE(r.diagnostics.empty());
  const Diagnostic& d = r.diagnostics.front();
  EXPECT_EQ(d.file, "bad.frag");
  EXPECT_EQ(d.line, 4);
  EXPECT_NE(d.message.find("foo"), std::string::npos) << d.message;
  EXPECT_EQ(formatDiagnostic(d).rfind("bad.frag:4: error: ", 0), 0u) << formatDiagnostic(d);
}

TEST(Compile, DefinesDoNotShiftLineNumbers) {
  const char* src =
      "#version 310 es\nprecision highp float;\nlayout(location = 0) out vec4 c;\n"
      "void main() {\n#if USE_RED\n  c = vec4(RED_VALUE);\n#else\n  c = undefinedThing;\n"
      "#endif\n}\n";
  SpirvResult good =
      compileToSpirv(Stage::Fragment, src, "d.frag", {{"USE_RED", "1"}, {"RED_VALUE", "0.5"}});
  EXPECT_TRUE(good.ok()) << formatDiagnostics(good.diagnostics);
  SpirvResult bad = compileToSpirv(Stage::Fragment, src, "d.frag", {{"USE_RED", "0"}});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.diagnostics.front().line, 8) << formatDiagnostics(bad.diagnostics);
}

TEST(Compile, InvalidDefineNameIsAnError) {
  SpirvResult r = compileToSpirv(Stage::Fragment, kFragment, "x.frag", {{"1BAD", "1"}});
  EXPECT_FALSE(r.ok());
}

TEST(Compile, EmptyInputIsAnErrorNotACrash) {
  SpirvResult r = compileToSpirv(Stage::Vertex, "", "empty.vert");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.value.empty());
  EXPECT_EQ(r.diagnostics.front().file, "empty.vert");
}

TEST(Compile, GarbageInputIsAnErrorNotACrash) {
  for (const char* src : {"\x01\x02\x03", "#version", "#version 310 es\n", "}}}}{{{{",
                          "#version 310 es\nvoid main() {"}) {
    SpirvResult r = compileToSpirv(Stage::Fragment, src, "garbage.frag");
    EXPECT_FALSE(r.ok()) << src;
  }
}

TEST(Compile, Version300IsRejectedWithAMessage) {
  SpirvResult r = compileToSpirv(Stage::Fragment, "#version 300 es\nvoid main(){}\n", "v.frag");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(formatDiagnostics(r.diagnostics).find("310"), std::string::npos)
      << formatDiagnostics(r.diagnostics);
}

TEST(Compile, WrongStageEntryIsRejectedDownstream) {
  Words fs = test::compileOk(Stage::Fragment, kFragment);
  TextResult e = emitEssl300(fs, Stage::Vertex);
  EXPECT_FALSE(e.ok());
  EXPECT_TRUE(e.value.empty());
}

TEST(Compile, KeepsSpecConstantsAndNames) {
  const char* src = R"(#version 310 es
precision highp float;
layout(constant_id = 3) const float GAMMA = 2.2;
layout(constant_id = 5) const bool FLAG = true;
layout(location = 0) out vec4 c;
void main() { c = vec4(FLAG ? GAMMA : 1.0); }
)";
  Words w = test::compileOk(Stage::Fragment, src);
  EXPECT_TRUE(containsSpecConstants(w));
  const auto specs = listSpecConstants(w);
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].specId, 3u);
  EXPECT_EQ(specs[0].name, "GAMMA");
  EXPECT_EQ(specs[0].type, SpecType::Float32);
  EXPECT_EQ(specs[1].specId, 5u);
  EXPECT_EQ(specs[1].type, SpecType::Bool);
  EXPECT_EQ(specs[1].defaultBits, 1u);
}

}  // namespace
}  // namespace jcf::spirv
