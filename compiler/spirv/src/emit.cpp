#include "jcf/spirv/emit.hpp"

#include <exception>
#include <spirv_cross/spirv_glsl.hpp>
#include <string>

#include "spirv_header.hpp"

namespace jcf::spirv {

TextResult emitEssl300(const Words& words, Stage stage) {
  TextResult result;
  if (!detail::checkModuleStage(words, stage, "emitEssl300", result.diagnostics)) return result;
  try {
    spirv_cross::CompilerGLSL glsl(words);
    spirv_cross::CompilerGLSL::Options options = glsl.get_common_options();
    options.es = true;
    options.version = 300;
    options.vulkan_semantics = false;
    options.separate_shader_objects = false;
    options.enable_420pack_extension = false;
    options.emit_line_directives = false;
    options.force_zero_initialized_variables = false;
    // highp everywhere by default: depth, positions and anything
    // reconstructed from depth must be highp. mediump only where the source
    // asked for it (RelaxedPrecision).
    options.fragment.default_float_precision = spirv_cross::CompilerGLSL::Options::Highp;
    options.fragment.default_int_precision = spirv_cross::CompilerGLSL::Options::Highp;
    glsl.set_common_options(options);
    result.value = glsl.compile();
  } catch (const std::exception& e) {
    result.value.clear();
    result.diagnostics.push_back(
        {Severity::Error, "<spirv>", 0, 0, std::string("SPIRV-Cross: ") + e.what()});
  }
  return result;
}

}  // namespace jcf::spirv
