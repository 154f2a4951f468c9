// Proves that emitted text is valid GLSL ES 3.00 (glslang, no SPIR-V).
#pragma once

#include <string_view>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

// Parses and links |essl| as one ES 3.00 stage with glslang (EShClientNone,
// default version 300, ES profile). Returns the errors, with line numbers of
// |essl| (warnings may be present too); no errors means valid.
std::vector<Diagnostic> checkEssl300(Stage stage, std::string_view essl,
                                     std::string_view fileName = "<essl>");

}  // namespace jcf::spirv
