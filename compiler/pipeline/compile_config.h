#pragma once
// jcfc's pipeline for one JCF: validated Config -> frame plan -> specialized programs ->
// reconciled plan -> Bundle -> proof that the bundle runs. Errors are collected, never thrown.

#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/spirv/types.hpp"
#include "pipeline/assemble_bundle.h"
#include "plan/frame_plan.h"
#include "variants/program_builder.h"

namespace jcf::pipeline {

struct CompileOutput {
  bundle::Bundle bundle;
  plan::FramePlan plan;  // as reconciled with the programs: what the bundle holds
  std::vector<CompiledProgram> programs;
  std::vector<spirv::Diagnostic> diagnostics;
  // Each requested program in plan order, and whether the disk cache held it (--verbose).
  std::vector<std::pair<std::string, bool>> programsFromCache;
  bool ok() const { return !spirv::hasErrors(diagnostics); }
};

// `sourceText` is the JCF as read (hashed into the bundle); `sourceName` its file name. When
// ok(), the bundle has passed bundle::checkExecutable: the runtime will accept it. Programs
// build on up to `jobs` threads; the output is byte-identical for every `jobs`.
CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName, int jobs = 1);
// The same with a caller's builder, whose memoized stages carry over between compiles (the
// budget report's fix trials compile many near-identical configs).
CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName, variants::ProgramBuilder& builder,
                            int jobs = 1);

}  // namespace jcf::pipeline
