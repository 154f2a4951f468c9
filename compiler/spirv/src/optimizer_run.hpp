// Runs a SPIRV-Tools pass list / the validator, collecting messages.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace spvtools {
class Optimizer;
}

namespace jcf::spirv::detail {

// Both run in the SPV_ENV_OPENGL_4_5 environment (glslang emits SPIR-V 1.0
// for the OpenGL client).
// Runs the passes that |registerPasses| adds on |words| (in place). The input
// is validated first. Returns false and appends errors on failure; |words| is
// then unchanged.
bool runPasses(Words& words, const std::function<void(spvtools::Optimizer&)>& registerPasses,
               std::string_view what, std::vector<Diagnostic>& out);

// spvtools::SpirvTools::Validate for the OpenGL 4.5 (ARB_gl_spirv) env.
bool validateModule(const Words& words, std::string_view what, std::vector<Diagnostic>& out);

}  // namespace jcf::spirv::detail
