#pragma once
// The samples per pixel of a JCF whose camera sets no "msaa": the budget profile's default
// when the frame fits it, else the most samples (halving) that do fit, else 1. The resolve
// costs the frame, so a default never turns a config that fits into one that does not; a JCF
// that sets "msaa" gets exactly that, and its report says when it is over.

#include <string>

#include "jcf/budget/profile.h"
#include "jcf/model.h"
#include "pipeline/compile_config.h"
#include "report/program_costs.h"

namespace jcf::report {

struct MsaaChoice {
  int samples = 1;
  std::string note;  // why fewer than the profile's default, for the report ("" otherwise)
  pipeline::CompileOutput compiled;  // `config` compiled with `samples`
};

// Compiles `config` (its camera.msaa 0 = unset) with each candidate count until the frame fits.
MsaaChoice compileWithDefaultMsaa(Config config, std::string_view sourceText,
                                  const std::string& sourceName, const budget::Profile& profile,
                                  variants::ProgramBuilder& builder, CostMemo& costs, int jobs);

}  // namespace jcf::report
