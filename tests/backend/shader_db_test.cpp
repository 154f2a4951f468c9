// The SHADER-DB parser on statistics captured from Mesa 22.3.6's bifrost_compiler (data/),
// and on every way a line can be unreadable.
#include "backend/shader_db.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace jcf::backend {
namespace {

std::string captured(const std::string& gpu) {
  std::ifstream in(std::string(JCF_BACKEND_TEST_DATA) + "/shaderdb-future-atom-" + gpu + ".txt");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ShaderDb, ReadsValhallStatisticsOfARealCompile) {
  ShaderDbOutput out = parseShaderDbOutput(captured("G57"));
  ASSERT_TRUE(out.errors.empty()) << out.errors.front();
  ASSERT_EQ(out.stages.size(), 3u);
  EXPECT_EQ(out.stages[0].stage, "MESA_SHADER_POSITION");
  EXPECT_EQ(out.stages[1].stage, "MESA_SHADER_VARYING");
  const ShaderDbStage& fs = out.stages[2];
  EXPECT_EQ(fs.stage, "MESA_SHADER_FRAGMENT");
  EXPECT_EQ(fs.shortStage(), "fragment");
  EXPECT_EQ(fs.format, ShaderDbFormat::Valhall);
  // 189 inst, 1.640625 cycles, 1.640625 fma, 0.921875 cvt, 1.125000 sfu, 1.062500 v,
  // 0.250000 t, 0.000000 ls, 96 quadwords, 2 threads, 0 loops, 0:0 spills:fills
  EXPECT_EQ(fs.instructions, 189u);
  EXPECT_DOUBLE_EQ(fs.cycles, 1.640625);
  EXPECT_DOUBLE_EQ(fs.fma, 1.640625);
  EXPECT_DOUBLE_EQ(fs.cvt, 0.921875);
  EXPECT_DOUBLE_EQ(fs.sfu, 1.125);
  EXPECT_DOUBLE_EQ(fs.varying, 1.0625);
  EXPECT_DOUBLE_EQ(fs.texture, 0.25);
  EXPECT_DOUBLE_EQ(fs.loadStore, 0);
  EXPECT_EQ(fs.quadwords, 96u);
  EXPECT_EQ(fs.threads, 2u);
  EXPECT_EQ(fs.loops, 0u);
  EXPECT_EQ(fs.spills, 0u);
  EXPECT_EQ(fs.fills, 0u);
  EXPECT_FALSE(fs.preloads);
  EXPECT_EQ(fs.boundPipe(), "fma");
  EXPECT_EQ(out.stages[1].boundPipe(), "load/store");  // 7 ls cycles
}

TEST(ShaderDb, ReadsBifrostV7StatisticsWithPreloads) {
  ShaderDbOutput out = parseShaderDbOutput(captured("G52"));
  ASSERT_TRUE(out.errors.empty()) << out.errors.front();
  ASSERT_EQ(out.stages.size(), 3u);
  // 166 inst, 127 tuples, 20 clauses, 5.125000 cycles, 5.125000 arith, 0.500000 texture,
  // 0.187500 vary, 0.000000 ldst, 112 quadwords, 2 threads, 14 preloads, 0 loops, 0:0
  const ShaderDbStage& fs = out.stages[2];
  EXPECT_EQ(fs.format, ShaderDbFormat::Bifrost);
  EXPECT_EQ(fs.instructions, 166u);
  EXPECT_EQ(fs.tuples, 127u);
  EXPECT_EQ(fs.clauses, 20u);
  EXPECT_DOUBLE_EQ(fs.cycles, 5.125);
  EXPECT_DOUBLE_EQ(fs.arith, 5.125);
  EXPECT_DOUBLE_EQ(fs.texture, 0.5);
  EXPECT_DOUBLE_EQ(fs.varying, 0.1875);
  EXPECT_DOUBLE_EQ(fs.loadStore, 0);
  EXPECT_EQ(fs.quadwords, 112u);
  EXPECT_EQ(fs.threads, 2u);
  ASSERT_TRUE(fs.preloads);
  EXPECT_EQ(*fs.preloads, 14u);
  EXPECT_EQ(fs.boundPipe(), "arith");
  EXPECT_EQ(out.stages[0].preloads, 0u);
}

TEST(ShaderDb, ReadsBifrostV6StatisticsWithoutPreloads) {
  ShaderDbOutput out = parseShaderDbOutput(captured("G72"));
  ASSERT_TRUE(out.errors.empty()) << out.errors.front();
  ASSERT_EQ(out.stages.size(), 3u);
  EXPECT_FALSE(out.stages[2].preloads);
  EXPECT_EQ(out.stages[2].threads, 1u);
  EXPECT_DOUBLE_EQ(out.stages[2].varying, 1.0625);
  EXPECT_EQ(out.stages[1].boundPipe(), "load/store");  // 9 ldst cycles
}

TEST(ShaderDb, IntegerFiguresWhereOlderMesaPrintedThem) {
  // Older trees printed Bifrost's texture, vary and ldst with %u.
  auto r = parseShaderDbLine(
      "SHADER-DB: MESA_SHADER_FRAGMENT shader: 17 inst, 12 tuples, 2 clauses, 2.000000 cycles, "
      "0.416667 arith, 1 texture, 0 vary, 2 ldst, 14 quadwords, 2 threads, 0 loops, 3:4 "
      "spills:fills\n");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_DOUBLE_EQ(r.stage().texture, 1);
  EXPECT_DOUBLE_EQ(r.stage().loadStore, 2);
  EXPECT_EQ(r.stage().spills, 3u);
  EXPECT_EQ(r.stage().fills, 4u);
  EXPECT_EQ(r.stage().boundPipe(), "load/store");
}

TEST(ShaderDb, OtherLinesAreIgnoredAndBadOnesNamed) {
  ShaderDbOutput out = parseShaderDbOutput(
      "some driver chatter\n" + captured("G57") +
      "SHADER-DB: MESA_SHADER_FRAGMENT shader: 23 inst, 0.25 cycles, 0.1 fma\n");
  EXPECT_EQ(out.stages.size(), 3u);
  ASSERT_EQ(out.errors.size(), 1u);
  EXPECT_NE(out.errors[0].find("line 5: missing 'cvt' at the end"), std::string::npos)
      << out.errors[0];
}

TEST(ShaderDb, UnreadableLinesSayWhy) {
  const std::string valhall =
      "SHADER-DB: MESA_SHADER_FRAGMENT shader: 23 inst, 0.250000 cycles, 0.140625 fma, 0.109375 "
      "cvt, 0.250000 sfu, 0.250000 v, 0.000000 t, 0.000000 ls, 16 quadwords, 2 threads, 0 loops, "
      "0:0 spills:fills";
  ASSERT_TRUE(parseShaderDbLine(valhall).ok());
  struct Case {
    std::string line, says;
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = valhall;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const Case cases[] = {
      {"SHADER-DB: garbage", "no 'shader: '"},
      {replaced("MESA_SHADER_FRAGMENT", "fragment stage"), "is not a Mesa stage name"},
      {replaced("0.140625 fma", "0.140625 fmb"), "expected 'fma' as figure 3, got '0.140625 fmb'"},
      {replaced("0.140625 fma", "x fma"), "'x' is not a number of cycles for 'fma'"},
      {replaced("0.140625 fma", "-1 fma"), "'-1' is not a number of cycles for 'fma'"},
      {replaced("0.140625 fma", "nan fma"), "'nan' is not a number of cycles for 'fma'"},
      {replaced("23 inst", "2.5 inst"), "'2.5' is not a count for 'inst'"},
      {replaced("0:0 spills", "0 spills"), "'0' is not a count for 'spills:fills'"},
      {replaced("0 loops, ", ""), "expected 'loops' as figure 11"},
      {valhall + ", 7 extras", "unexpected '7 extras' after the last figure"},
      {"SHADER-DB: MESA_SHADER_FRAGMENT shader: 23 inst", "too few figures"},
  };
  for (const Case& c : cases) {
    auto r = parseShaderDbLine(c.line);
    ASSERT_FALSE(r.ok()) << c.line;
    EXPECT_NE(r.error().find(c.says), std::string::npos) << r.error();
    EXPECT_NE(r.error().find(c.line), std::string::npos) << "the line is quoted: " << r.error();
  }
}

}  // namespace
}  // namespace jcf::backend
