#pragma once
// The cost of every program of one compiled config, by program name and by each alias.

#include <map>
#include <string>

#include "jcf/budget/cost.h"
#include "pipeline/compile_config.h"

namespace jcf::report {

std::map<std::string, budget::ProgramCost> costsOf(const pipeline::CompileOutput& compiled);

}  // namespace jcf::report
