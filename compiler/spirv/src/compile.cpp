#include "jcf/spirv/compile.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <climits>
#include <string>

#include "glslang_log.hpp"
#include "glslang_process.hpp"

namespace jcf::spirv {
namespace {

EShLanguage toGlslang(Stage stage) {
  return stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
}

bool isValidDefineName(const std::string& name) {
  if (name.empty()) return false;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (!alpha && !(digit && i > 0)) return false;
  }
  return true;
}

Diagnostic error(std::string_view fileName, std::string message, int line = 0) {
  Diagnostic d;
  d.file = std::string(fileName);
  d.line = line;
  d.message = std::move(message);
  return d;
}

}  // namespace

SpirvResult compileToSpirv(Stage stage, std::string_view source, std::string_view fileName,
                           const Defines& defines) {
  SpirvResult result;
  const std::string name(fileName.empty() ? std::string_view("<source>") : fileName);

  if (source.empty()) {
    result.diagnostics.push_back(error(name, "empty shader source"));
    return result;
  }
  if (source.size() > static_cast<size_t>(INT_MAX)) {
    result.diagnostics.push_back(error(name, "shader source too large"));
    return result;
  }
  if (source.find('\0') != std::string_view::npos) {
    result.diagnostics.push_back(error(name, "shader source contains a NUL character"));
    return result;
  }

  std::string preamble;
  for (const auto& [key, value] : defines) {
    if (!isValidDefineName(key) || value.find('\n') != std::string::npos) {
      result.diagnostics.push_back(error(name, "invalid define '" + key + "'"));
      continue;
    }
    preamble += "#define " + key + (value.empty() ? "" : " " + value) + "\n";
  }
  if (!result.ok()) return result;

  detail::ensureGlslangInitialized();

  const EShLanguage lang = toGlslang(stage);
  glslang::TShader shader(lang);
  const char* strings[] = {source.data()};
  const int lengths[] = {static_cast<int>(source.size())};
  const char* names[] = {name.c_str()};
  shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
  shader.setPreamble(preamble.c_str());
  // OpenGL client: keeps default-block uniforms (`uniform vec4 c;`), which is
  // what ES 3.0 binds with glUniform*, and gl_VertexID; spec constants are
  // supported by ARB_gl_spirv. SPIR-V 1.0 is what SPIRV-Cross/ESSL need.
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientOpenGL, 100);
  shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  shader.setAutoMapLocations(true);
  shader.setAutoMapBindings(true);

  const auto messages = static_cast<EShMessages>(EShMsgSpvRules);
  const bool parsed = shader.parse(GetDefaultResources(), 310, EEsProfile, false, false, messages);
  detail::parseGlslangLog(shader.getInfoLog(), name, result.diagnostics);
  if (!parsed) {
    if (result.ok()) result.diagnostics.push_back(error(name, "glslang failed to parse"));
    return result;
  }

  glslang::TProgram program;
  program.addShader(&shader);
  const bool linked = program.link(messages) && program.mapIO();
  detail::parseGlslangLog(program.getInfoLog(), name, result.diagnostics);
  if (!linked) {
    if (result.ok()) result.diagnostics.push_back(error(name, "glslang failed to link"));
    return result;
  }

  const glslang::TIntermediate* intermediate = program.getIntermediate(lang);
  if (intermediate == nullptr) {
    result.diagnostics.push_back(error(name, "glslang produced no intermediate code"));
    return result;
  }
  glslang::SpvOptions options;
  options.generateDebugInfo = false;
  options.stripDebugInfo = false;   // keep OpName: varyings are matched by name
  options.disableOptimizer = true;  // our own pass order runs in specialize()
  options.validate = false;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*intermediate, result.value, &logger, &options);
  const std::string messagesText = logger.getAllMessages();
  if (!messagesText.empty()) {
    Diagnostic d = error(name, messagesText);
    d.severity =
        messagesText.find("error") != std::string::npos ? Severity::Error : Severity::Warning;
    result.diagnostics.push_back(std::move(d));
  }
  if (result.value.empty()) {
    result.diagnostics.push_back(error(name, "glslang produced no SPIR-V"));
  }
  if (!result.ok()) result.value.clear();
  return result;
}

}  // namespace jcf::spirv
