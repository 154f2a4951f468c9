// Turns a glslang info log into Diagnostics.
#pragma once

#include <string_view>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv::detail {

// glslang prints "ERROR: <name>:<line>: '<token>' : <message>" (the name is
// the one given to setStringsWithLengthsAndNames, or the string index "0").
// glslang 12 reports no column, so column stays 0. Summary lines such as
// "ERROR: 1 compilation errors.  No code generated." are dropped when a
// located error exists. |fileName| replaces the name glslang printed.
void parseGlslangLog(std::string_view log, std::string_view fileName, std::vector<Diagnostic>& out);

}  // namespace jcf::spirv::detail
