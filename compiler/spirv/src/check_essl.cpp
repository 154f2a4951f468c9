#include "jcf/spirv/check_essl.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <climits>
#include <string>

#include "glslang_log.hpp"
#include "glslang_process.hpp"

namespace jcf::spirv {

std::vector<Diagnostic> checkEssl300(Stage stage, std::string_view essl,
                                     std::string_view fileName) {
  std::vector<Diagnostic> out;
  const std::string name(fileName);
  if (essl.empty() || essl.size() > static_cast<size_t>(INT_MAX) ||
      essl.find('\0') != std::string_view::npos) {
    out.push_back({Severity::Error, name, 0, 0, "empty or malformed ESSL text"});
    return out;
  }
  if (essl.substr(0, 15) != "#version 300 es") {
    out.push_back({Severity::Error, name, 1, 0, "ESSL text must start with '#version 300 es'"});
    return out;
  }
  detail::ensureGlslangInitialized();
  const EShLanguage lang = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  const char* strings[] = {essl.data()};
  const int lengths[] = {static_cast<int>(essl.size())};
  const char* names[] = {name.c_str()};
  shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientNone, 0);
  shader.setEnvClient(glslang::EShClientNone, static_cast<glslang::EShTargetClientVersion>(0));
  shader.setEnvTarget(glslang::EShTargetNone, static_cast<glslang::EShTargetLanguageVersion>(0));
  const bool parsed =
      shader.parse(GetDefaultResources(), 300, EEsProfile, false, false, EShMsgDefault);
  detail::parseGlslangLog(shader.getInfoLog(), name, out);
  if (parsed) {
    glslang::TProgram program;
    program.addShader(&shader);
    const bool linked = program.link(EShMsgDefault);
    detail::parseGlslangLog(program.getInfoLog(), name, out);
    if (!linked && !hasErrors(out)) out.push_back({Severity::Error, name, 0, 0, "link failed"});
  } else if (!hasErrors(out)) {
    out.push_back({Severity::Error, name, 0, 0, "glslang rejected the ESSL text"});
  }
  return out;
}

}  // namespace jcf::spirv
