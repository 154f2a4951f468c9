#pragma once
// jcfc's pipeline for one JCF: validated Config -> frame plan -> specialized programs ->
// Bundle. Errors are collected, never thrown.

#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/spirv/types.hpp"
#include "plan/frame_plan.h"

namespace jcf::pipeline {

struct CompiledProgram {
  std::string name;
  spirv::Words vertexSpirv, fragmentSpirv;  // final specialized SPIR-V (for the budget)
  std::vector<std::string> aliases;         // identical variants stored once under `name`
};

struct CompileOutput {
  bundle::Bundle bundle;
  plan::FramePlan plan;
  std::vector<CompiledProgram> programs;
  std::vector<spirv::Diagnostic> diagnostics;
  bool ok() const { return !spirv::hasErrors(diagnostics); }
};

// `sourceText` is the JCF as read (hashed into the bundle); `sourceName` its file name.
CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName);

}  // namespace jcf::pipeline
