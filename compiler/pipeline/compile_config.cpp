#include "pipeline/compile_config.h"

#include <span>

#include "jcf/bundle/checksum.h"
#include "jcf/bundle/executable.h"
#include "pipeline/reconcile.h"
#include "variants/program_builder.h"

#ifndef JCF_VERSION
#define JCF_VERSION "0.0.0"
#endif

namespace jcf::pipeline {
namespace {

std::map<std::string, variants::BuiltProgram> buildPrograms(const plan::FramePlan& plan,
                                                            variants::ProgramBuilder& builder,
                                                            CompileOutput& out) {
  std::map<std::string, variants::BuiltProgram> built;
  for (const auto& request : plan.programs) {
    auto result = builder.build(request);
    for (auto& d : result.diagnostics) out.diagnostics.push_back(d);
    if (result.ok()) built.emplace(request.name, std::move(result.value));
  }
  return built;
}

std::map<std::string, bundle::Program> programsByName(
    const std::map<std::string, variants::BuiltProgram>& built) {
  std::map<std::string, bundle::Program> out;
  for (const auto& [name, program] : built) out.emplace(name, program.program);
  return out;
}

}  // namespace

CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName) {
  variants::ProgramBuilder builder;
  return compileConfig(config, sourceText, sourceName, builder);
}

CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName, variants::ProgramBuilder& builder) {
  CompileOutput out;
  out.plan = plan::planFrame(config);
  auto built = buildPrograms(out.plan, builder, out);
  if (!out.ok()) return out;
  reconcilePlan(out.plan, programsByName(built));

  AssembledBundle assembled = assembleBundle(config, out.plan, std::move(built));
  out.diagnostics.insert(out.diagnostics.end(), assembled.diagnostics.begin(),
                         assembled.diagnostics.end());
  out.bundle = std::move(assembled.bundle);
  out.programs = std::move(assembled.programs);
  bundle::Bundle& b = out.bundle;
  b.compilerVersion = std::string("jcfc ") + JCF_VERSION;
  b.sourceName = sourceName;
  b.sourceHash = bundle::sha256(
      std::span(reinterpret_cast<const std::uint8_t*>(sourceText.data()), sourceText.size()));
  if (!out.ok()) return out;

  // The proof: a bundle the device would refuse is never handed on to be written.
  if (std::string problem = bundle::checkExecutable(b); !problem.empty())
    out.diagnostics.push_back({spirv::Severity::Error, sourceName, 0, 0,
                               "internal error: the bundle would not run: " + problem});
  return out;
}

}  // namespace jcf::pipeline
