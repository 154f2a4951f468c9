#pragma once
// Helpers of the budget tests: compile a hand-written #version 310 es stage and cost it.

#include <gtest/gtest.h>

#include <string>

#include "jcf/budget/cost.h"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/specialize.hpp"

namespace jcf::budget::testing {

inline spirv::Words optimizedSpirv(spirv::Stage stage, const std::string& source) {
  auto compiled = spirv::compileToSpirv(stage, source, "test.glsl");
  EXPECT_TRUE(compiled.ok()) << spirv::formatDiagnostics(compiled.diagnostics);
  if (!compiled.ok()) return {};
  auto optimized = spirv::optimize(compiled.value);
  EXPECT_TRUE(optimized.ok()) << spirv::formatDiagnostics(optimized.diagnostics);
  return optimized.value;
}

inline StageCost costOf(spirv::Stage stage, const std::string& source) {
  StageCost c = analyzeStage(optimizedSpirv(stage, source), stage, source);
  EXPECT_EQ(c.error, "");
  return c;
}

inline StageCost fragmentCost(const std::string& body) {
  return costOf(spirv::Stage::Fragment, "#version 310 es\nprecision highp float;\n" + body);
}

}  // namespace jcf::budget::testing
