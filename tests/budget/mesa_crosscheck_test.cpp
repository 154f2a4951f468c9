// Independent check: Mesa's own optimized NIR (MESA_GLSL=dump, Mesa 22.3 llvmpipe) of every
// program of every paper config, against our SPIR-V counts of the same variants.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "jcf/budget/cost.h"
#include "jcf/validate.h"
#include "mesa_nir.h"
#include "model_agreement.h"
#include "pipeline/compile_config.h"

namespace jcf::budget {
namespace {

using testing::MesaContext;
using testing::NirCounts;

TEST(BudgetMesa, ParsesNirDumpLines) {
  const std::string dump = R"(shader: MESA_SHADER_FRAGMENT
impl main {
	vec1 32 ssa_0 = load_const (0x3f800000 = 1.000000)
	vec1 32 ssa_6 = fmul ssa_34, ssa_34
	vec4 32 ssa_9 = fadd ssa_1, ssa_2
	vec1 32 ssa_11 = deref_var &t (uniform sampler2D)
	vec4 16 ssa_13 = (float16)tex ssa_12 (coord), 0 (texture), 0 (sampler)
	vec4 32 ssa_28 = vec4 ssa_23, ssa_24, ssa_25, ssa_26
}
)";
  const NirCounts c = testing::parseFragmentNir(dump);
  EXPECT_TRUE(c.found);
  EXPECT_EQ(c.alu, 5.0);
  EXPECT_EQ(c.texture, 1.0);
}

TEST(BudgetMesa, SpearmanOfKnownRanks) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
}

TEST(BudgetMesa, NirCountsAgreeWithOurs) {
  MesaContext gl;
  ASSERT_TRUE(gl.ok()) << gl.error();
  std::vector<double> ours, mesa;
  int textureMismatches = 0, programs = 0;
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    std::ifstream in(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json");
    std::ostringstream s;
    s << in.rdbuf();
    LoadResult loaded = loadConfigText(s.str(), name);
    ASSERT_TRUE(loaded.config.has_value());
    const auto out = pipeline::compileConfig(*loaded.config, s.str(), name);
    ASSERT_TRUE(out.ok());
    for (const auto& p : out.programs) {
      const bundle::Program* bp = nullptr;
      for (const auto& b : out.bundle.programs)
        if (b.name == p.name) bp = &b;
      ASSERT_NE(bp, nullptr);
      bool linked = false;
      std::string log;
      const std::string dump = gl.linkAndCapture(bp->vertexSource, bp->fragmentSource, linked, log);
      EXPECT_TRUE(linked) << name << "/" << p.name << ": " << log;
      const NirCounts nir = testing::parseFragmentNir(dump);
      ASSERT_TRUE(nir.found) << "no fragment NIR in the MESA_GLSL=dump output of " << p.name;
      const StageCost c = analyzeStage(p.fragmentSpirv, Stage::Fragment, bp->fragmentSource);
      ours.push_back(c.arithmeticOps);
      mesa.push_back(nir.alu);
      ++programs;
      if (static_cast<double>(c.textureSamples) != nir.texture) ++textureMismatches;
      std::printf(
          "  %-14s %-26s ours: arith %6.0f (fma %5.0f cvt %3.0f sfu %3.0f) tex %3u | "
          "mesa: alu %6.0f tex %3.0f\n",
          name, p.name.c_str(), c.arithmeticOps, c.total.fma, c.total.cvt, c.total.sfu,
          c.textureSamples, nir.alu, nir.texture);
      std::string ops;
      for (const auto& [op, count] : nir.ops) ops += " " + op + ":" + std::to_string(int(count));
      std::printf("      mesa ops:%s\n", ops.c_str());
      EXPECT_EQ(static_cast<double>(c.textureSamples), nir.texture) << name << "/" << p.name;
    }
  }
  const double rho = spearman(ours, mesa);
  std::printf("Spearman rank correlation (arithmetic, %d programs): %.3f; texture mismatches: %d\n",
              programs, rho, textureMismatches);
  EXPECT_GE(rho, 0.8);
}

}  // namespace
}  // namespace jcf::budget
