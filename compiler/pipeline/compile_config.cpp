#include "pipeline/compile_config.h"

#include <span>

#include "jcf/bundle/checksum.h"
#include "jcf/bundle/executable.h"
#include "pipeline/parallel.h"
#include "pipeline/reconcile.h"
#include "pipeline/render_passes.h"
#include "variants/program_builder.h"

#ifndef JCF_VERSION
#define JCF_VERSION "0.0.0"
#endif

namespace jcf::pipeline {
namespace {

// Every program on up to `jobs` threads; results and diagnostics are merged in plan order, so
// the output does not depend on `jobs` or timing.
std::map<std::string, variants::BuiltProgram> buildPrograms(const plan::FramePlan& plan,
                                                            variants::ProgramBuilder& builder,
                                                            int jobs, CompileOutput& out) {
  std::vector<spirv::Result<variants::BuiltProgram>> results(plan.programs.size());
  runIndexed(plan.programs.size(), jobs,
             [&](std::size_t i) { results[i] = builder.build(plan.programs[i]); });
  std::map<std::string, variants::BuiltProgram> built;
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (auto& d : results[i].diagnostics) out.diagnostics.push_back(d);
    out.programsFromCache.emplace_back(plan.programs[i].name, results[i].value.fromCache);
    if (results[i].ok()) built.emplace(plan.programs[i].name, std::move(results[i].value));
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
                            const std::string& sourceName, int jobs) {
  variants::ProgramBuilder builder;
  return compileConfig(config, sourceText, sourceName, builder, jobs);
}

CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName, variants::ProgramBuilder& builder,
                            int jobs) {
  CompileOutput out;
  out.plan = plan::planFrame(config);
  auto built = buildPrograms(out.plan, builder, jobs, out);
  if (!out.ok()) return out;
  reconcilePlan(out.plan, programsByName(built));

  AssembledBundle assembled = assembleBundle(config, out.plan, std::move(built));
  out.diagnostics.insert(out.diagnostics.end(), assembled.diagnostics.begin(),
                         assembled.diagnostics.end());
  out.bundle = std::move(assembled.bundle);
  out.programs = std::move(assembled.programs);
  bundle::Bundle& b = out.bundle;
  b.renderPasses = planRenderPasses(b);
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
