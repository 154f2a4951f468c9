// GLSL (#version 310 es) -> SPIR-V with glslang, in process.
#pragma once

#include <string_view>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

// Compiles one stage of `#version 310 es` GLSL to SPIR-V 1.0 for the
// OpenGL client (GL_ARB_gl_spirv semantics; see README for why not Vulkan).
// |defines| become "#define NAME VALUE" lines in a preamble, so source line
// numbers in diagnostics are unchanged. Errors carry |fileName| and the line.
// Debug names are kept (ES 3.0 matches varyings by name).
SpirvResult compileToSpirv(Stage stage, std::string_view source, std::string_view fileName,
                           const Defines& defines = {});

}  // namespace jcf::spirv
