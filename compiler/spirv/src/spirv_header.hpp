// Minimal checks on a SPIR-V word stream before handing it to a library.
#pragma once

#include <string_view>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv::detail {

// True when |words| starts with a SPIR-V header (magic, bound) and holds
// something after it. Otherwise appends an error naming |what|.
bool checkModuleHeader(const Words& words, std::string_view what, std::vector<Diagnostic>& out);

// checkModuleHeader plus: the module has exactly one OpEntryPoint and it is
// for |stage|.
bool checkModuleStage(const Words& words, Stage stage, std::string_view what,
                      std::vector<Diagnostic>& out);

Diagnostic spirvError(std::string message);

}  // namespace jcf::spirv::detail
