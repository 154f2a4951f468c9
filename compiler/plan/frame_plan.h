#pragma once
// The frame plan: the ordered passes, their render targets and the programs they need,
// derived from a validated Config. Everything the JCF does not call for is left out here.

#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/number_text.h"
#include "variants/program_request.h"

namespace jcf::plan {

inline constexpr std::uint32_t kShadowMapSize = 1024;

struct FramePlan {
  std::vector<bundle::Target> targets;
  std::vector<bundle::Pass> passes;  // in execution order
  std::vector<variants::ProgramRequest> programs;
  std::vector<std::string> skipped;  // what was left out and why (for the report)
};

FramePlan planFrame(const Config& config);

}  // namespace jcf::plan
