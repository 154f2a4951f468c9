#include "compile_test_support.h"

#include <fstream>
#include <sstream>

namespace jcf::testing {

pipeline::CompileOutput compileText(const std::string& text, const std::string& name) {
  LoadResult loaded = loadConfigText(text, name);
  EXPECT_TRUE(loaded.config.has_value()) << formatText(loaded.diagnostics);
  if (!loaded.config) return {};
  pipeline::CompileOutput out = pipeline::compileConfig(*loaded.config, text, name);
  EXPECT_TRUE(out.ok()) << spirv::formatDiagnostics(out.diagnostics);
  return out;
}

pipeline::CompileOutput compilePaperConfig(const std::string& name) {
  std::ifstream in(configPath(name), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return compileText(s.str(), name + ".json");
}

const bundle::Program* findProgram(const bundle::Bundle& b, const std::string& name) {
  for (const auto& p : b.programs)
    if (p.name == name) return &p;
  return nullptr;
}

const bundle::Pass* findPass(const bundle::Bundle& b, const std::string& name) {
  for (const auto& p : b.passes)
    if (p.name == name) return &p;
  return nullptr;
}

bool hasTarget(const bundle::Bundle& b, const std::string& name) {
  for (const auto& t : b.targets)
    if (t.name == name) return true;
  return false;
}

std::string programOf(const bundle::Bundle& b, const bundle::Pass& pass) {
  return b.programs.at(pass.program).name;
}

std::vector<std::string> colorTargetsOf(const bundle::Bundle& b, const bundle::Pass& pass) {
  std::vector<std::string> names;
  for (const auto& a : pass.colorTargets) names.push_back(b.targets.at(a.target).name);
  return names;
}

std::string depthTargetOf(const bundle::Bundle& b, const bundle::Pass& pass) {
  return pass.depthTarget == bundle::kNoIndex ? "" : b.targets.at(pass.depthTarget).name;
}

std::vector<std::string> inputTargetsOf(const bundle::Bundle& b, const bundle::Pass& pass) {
  std::vector<std::string> names;
  for (const auto& in : pass.inputs) names.push_back(b.targets.at(in.target).name);
  return names;
}

std::size_t countOf(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1))
    ++n;
  return n;
}

std::string singleShaderConfig(const std::string& shader, const std::string& extraShaders,
                               const std::string& postEffects, bool orthographic) {
  return std::string(R"({"camera": {"orthographic": )") + (orthographic ? "true" : "false") +
         R"(}, "mapping": {"atom": "s", "connector": "s", "post_effects": )" + postEffects +
         R"(}, "shaders": [{"name": "s", )" + shader + "}" + extraShaders +
         R"(], "lights": [{"type": "directional", "position": [1, 1, 1]}]})";
}

}  // namespace jcf::testing
