#pragma once
// The cost of every program of one compiled config, by program name and by each alias. Costs
// are memoized by the code they analyze: across the configs of one jcfc call (and the budget
// report's fix trials) most programs repeat, and a warm compile would otherwise spend most of
// its time re-analyzing SPIR-V it has costed already.

#include <map>
#include <string>

#include "jcf/budget/cost.h"
#include "pipeline/compile_config.h"
#include "variants/memo.h"

namespace jcf::report {

class CostMemo {
 public:
  budget::ProgramCost program(const std::string& name, const spirv::Words& vertex,
                              const spirv::Words& fragment, std::string_view vertexEssl,
                              std::string_view fragmentEssl);
  budget::StageCost stage(const spirv::Words& words, budget::Stage stage);

 private:
  variants::Memo<std::string, budget::ProgramCost> programs_;  // by the bytes analyzed
  variants::Memo<std::string, budget::StageCost> stages_;
};

std::map<std::string, budget::ProgramCost> costsOf(const pipeline::CompileOutput& compiled,
                                                   CostMemo& memo);

}  // namespace jcf::report
