#pragma once
// Compiles JCFs in-process for the compiler tests.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"

namespace jcf::testing {

inline std::string configPath(const std::string& name) {
  return std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json";
}

// Compiles JCF text; fails the test (with all diagnostics) when it does not compile.
pipeline::CompileOutput compileText(const std::string& text, const std::string& name = "t.json");
pipeline::CompileOutput compilePaperConfig(const std::string& name);

const bundle::Program* findProgram(const bundle::Bundle& b, const std::string& name);
const bundle::Pass* findPass(const bundle::Bundle& b, const std::string& name);
bool hasTarget(const bundle::Bundle& b, const std::string& name);
// Names behind a pass's indices, for readable expectations.
std::string programOf(const bundle::Bundle& b, const bundle::Pass& pass);
std::vector<std::string> colorTargetsOf(const bundle::Bundle& b, const bundle::Pass& pass);
std::string depthTargetOf(const bundle::Bundle& b, const bundle::Pass& pass);  // "" for none
std::vector<std::string> inputTargetsOf(const bundle::Bundle& b, const bundle::Pass& pass);
std::size_t countOf(const std::string& haystack, const std::string& needle);

// A one-shader JCF: `shader` is the JSON of the definition named "s", mapped to both objects.
std::string singleShaderConfig(const std::string& shader, const std::string& extraShaders = "",
                               const std::string& postEffects = "[]", bool orthographic = false);

}  // namespace jcf::testing
