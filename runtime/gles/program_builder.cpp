#include "jcf/gles/program_builder.h"

#include <limits>

#include "jcf/gles/gl_error.h"

namespace jcf::gles {
namespace {

// Appends `text` to `log`, each line prefixed with "<origin>: ".
void appendLog(std::string& log, std::string_view origin, std::string_view text) {
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    while (!line.empty() && (line.back() == '\r' || line.back() == '\0')) line.remove_suffix(1);
    if (!line.empty()) {
      log.append(origin).append(": ").append(line).append("\n");
    }
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

std::string shaderInfoLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::string text(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  glGetShaderInfoLog(shader, length, &written, text.data());
  text.resize(static_cast<std::size_t>(written));
  return text;
}

std::string programInfoLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::string text(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  glGetProgramInfoLog(program, length, &written, text.data());
  text.resize(static_cast<std::size_t>(written));
  return text;
}

// Returns the shader (0 on failure) and appends its log.
GLuint compile(GLenum stage, std::string_view origin, std::string_view source, std::string& log) {
  if (source.size() > static_cast<std::size_t>(std::numeric_limits<GLint>::max())) {
    appendLog(log, origin, "source too long");
    return 0;
  }
  const GLuint shader = glCreateShader(stage);
  if (shader == 0) {
    appendLog(log, origin, "glCreateShader failed: " + checkGlError("glCreateShader"));
    return 0;
  }
  const GLchar* text = source.data();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint status = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
  const std::string info = shaderInfoLog(shader);
  appendLog(log, origin, info);
  if (status != GL_TRUE) {
    if (info.empty()) appendLog(log, origin, "compilation failed (driver gave no log)");
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

bool isSampler(GLenum type) {
  switch (type) {
    case GL_SAMPLER_2D:
    case GL_SAMPLER_3D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_2D_ARRAY_SHADOW:
    case GL_SAMPLER_CUBE_SHADOW:
    case GL_INT_SAMPLER_2D:
    case GL_INT_SAMPLER_3D:
    case GL_INT_SAMPLER_CUBE:
    case GL_INT_SAMPLER_2D_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_3D:
    case GL_UNSIGNED_INT_SAMPLER_CUBE:
    case GL_UNSIGNED_INT_SAMPLER_2D_ARRAY:
      return true;
    default:
      return false;
  }
}

// Type of the active uniform called `name` ("tex" also matches "tex[0]"), or 0 if not found.
GLenum activeUniformType(GLuint program, const std::string& name) {
  GLint count = 0;
  GLint maxLength = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::string buffer(static_cast<std::size_t>(maxLength > 0 ? maxLength : 1), '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, static_cast<GLuint>(i), maxLength, &length, &size, &type,
                       buffer.data());
    const std::string_view active(buffer.data(), static_cast<std::size_t>(length));
    if (active == name || (active.ends_with("[0]") && active.substr(0, active.size() - 3) == name))
      return type;
  }
  return 0;
}

}  // namespace

ProgramBuild buildProgram(std::string_view vertexSource, std::string_view fragmentSource,
                          bool retrievableBinary) {
  ProgramBuild result;
  const GLuint vertex = compile(GL_VERTEX_SHADER, "vertex shader", vertexSource, result.log);
  const GLuint fragment =
      compile(GL_FRAGMENT_SHADER, "fragment shader", fragmentSource, result.log);
  if (vertex == 0 || fragment == 0) {
    if (vertex != 0) glDeleteShader(vertex);
    if (fragment != 0) glDeleteShader(fragment);
    return result;
  }
  const GLuint program = glCreateProgram();
  if (program == 0) {
    appendLog(result.log, "link", "glCreateProgram failed: " + checkGlError("glCreateProgram"));
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    return result;
  }
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  if (retrievableBinary) glProgramParameteri(program, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
  glLinkProgram(program);
  GLint status = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &status);
  const std::string info = programInfoLog(program);
  appendLog(result.log, "link", info);
  glDetachShader(program, vertex);
  glDetachShader(program, fragment);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  if (status != GL_TRUE) {
    if (info.empty()) appendLog(result.log, "link", "link failed (driver gave no log)");
    glDeleteProgram(program);
    return result;
  }
  result.program = program;
  result.ok = true;
  return result;
}

std::vector<BindingWarning> bindSamplersByName(
    GLuint program, const std::vector<std::pair<std::string, GLuint>>& nameToUnit) {
  std::vector<BindingWarning> warnings;
  GLint maxUnits = 0;
  glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &maxUnits);
  GLint previous = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
  glUseProgram(program);
  for (const auto& [name, unit] : nameToUnit) {
    const GLint location = glGetUniformLocation(program, name.c_str());
    if (location < 0) {
      warnings.push_back({name, "sampler '" + name +
                                    "' is not an active uniform (unused, optimized out, or "
                                    "misspelt): not bound"});
      continue;
    }
    const GLenum type = activeUniformType(program, name);
    if (!isSampler(type)) {
      warnings.push_back({name, "uniform '" + name + "' is not a sampler: not bound"});
      continue;
    }
    if (unit >= static_cast<GLuint>(maxUnits)) {
      warnings.push_back({name, "sampler '" + name + "': unit " + std::to_string(unit) +
                                    " >= GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (" +
                                    std::to_string(maxUnits) + "): not bound"});
      continue;
    }
    glUniform1i(location, static_cast<GLint>(unit));
  }
  glUseProgram(static_cast<GLuint>(previous));
  return warnings;
}

std::vector<BindingWarning> bindUniformBlocksByName(
    GLuint program, const std::vector<std::pair<std::string, GLuint>>& nameToBinding) {
  std::vector<BindingWarning> warnings;
  GLint maxBindings = 0;
  glGetIntegerv(GL_MAX_UNIFORM_BUFFER_BINDINGS, &maxBindings);
  for (const auto& [name, binding] : nameToBinding) {
    const GLuint index = glGetUniformBlockIndex(program, name.c_str());
    if (index == GL_INVALID_INDEX) {
      warnings.push_back({name, "uniform block '" + name +
                                    "' is not active (unused, optimized out, or misspelt): "
                                    "not bound"});
      continue;
    }
    if (binding >= static_cast<GLuint>(maxBindings)) {
      warnings.push_back({name, "uniform block '" + name + "': binding " + std::to_string(binding) +
                                    " >= GL_MAX_UNIFORM_BUFFER_BINDINGS (" +
                                    std::to_string(maxBindings) + "): not bound"});
      continue;
    }
    glUniformBlockBinding(program, index, binding);
  }
  return warnings;
}

}  // namespace jcf::gles
