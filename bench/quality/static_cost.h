#pragma once
// Compiles a JCF in-process and prices it with the budget model (compiler/budget) on a profile.

#include <string>

#include "jcf/budget/profile.h"
#include "jcf/budget/verdict.h"
#include "pipeline/compile_config.h"

namespace jcf::quality {

struct StaticCost {
  double effectCyclesPerPixel = 0;  // passes whose program belongs to `effectPrefix`
  double frameCyclesPerPixel = 0;
  double programCycles = 0;         // the effect's dearest program, fragment longest path
  double frameSamplesPerPixel = 0;  // texture samples per output pixel, the whole frame
  bool fits = false;                // every program and frame limit of the profile passes
  std::string overLimits;
  budget::FrameCost frame;  // every pass of the frame (bench/style_cost prints them)
};

// Throws std::runtime_error with the diagnostics when the JCF does not compile.
pipeline::CompileOutput compileJcf(const std::string& text, const std::string& name);
StaticCost staticCost(const pipeline::CompileOutput& compiled, const std::string& effectPrefix,
                      const budget::Profile& profile);

}  // namespace jcf::quality
