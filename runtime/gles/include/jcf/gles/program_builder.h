#pragma once

#include <GLES3/gl3.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jcf::gles {

// Result of buildProgram. `program` is 0 unless ok; the caller owns a non-zero program
// (glDeleteProgram, with the context current).
struct ProgramBuild {
  GLuint program = 0;
  // Compile and link logs, each line prefixed by its origin:
  // "vertex shader: ...", "fragment shader: 0:12(3): error: ...", "link: ...".
  // May be non-empty on success (driver warnings).
  std::string log;
  bool ok = false;
};

// Compiles both stages (sources used as given: they must start with "#version 300 es" or
// later), links them, deletes the shader objects, and on any failure deletes the program.
// Both stages are always compiled so that both logs are reported. Needs a current context.
// `retrievableBinary` sets GL_PROGRAM_BINARY_RETRIEVABLE_HINT before linking, so that
// glGetProgramBinary can save the result (program_cache.h).
ProgramBuild buildProgram(std::string_view vertexSource, std::string_view fragmentSource,
                          bool retrievableBinary = false);

// A name that could not be bound, and why. Not fatal: the compiler removes uniforms that the
// code does not use, so an inactive name is expected after specialization, but the caller
// must see it (a misspelt name looks exactly the same).
struct BindingWarning {
  std::string name;
  std::string message;
};

// glUniform1i(location(name), unit) for each pair (ES 3.0 has no layout(binding)); the
// program's current-program binding is restored afterwards. Warns for names that are not
// active uniforms, active uniforms that are not samplers, and units beyond
// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (those are not bound).
std::vector<BindingWarning> bindSamplersByName(
    GLuint program, const std::vector<std::pair<std::string, GLuint>>& nameToUnit);

// glUniformBlockBinding(index(name), binding) for each pair. Warns for names that are not
// active uniform blocks and for bindings beyond GL_MAX_UNIFORM_BUFFER_BINDINGS (not bound).
std::vector<BindingWarning> bindUniformBlocksByName(
    GLuint program, const std::vector<std::pair<std::string, GLuint>>& nameToBinding);

}  // namespace jcf::gles
