#include "session/compile_step.h"

#include <filesystem>

#include "jcf/bundle/codec.h"
#include "jcf/fileio/read_file.h"
#include "jcf/json_document.h"
#include "jcf/validate.h"
#include "report/msaa_choice.h"

namespace jcf::session {

CompileStep compileFile(const std::string& path, const CompileContext& context) {
  CompileStep step;
  if (std::string e = fileio::readFileLimited(path, kMaxDocumentBytes, step.text); !e.empty()) {
    step.text.clear();
    step.diagnostics.add({Severity::Error, path, {1, 1}, "", e, ""});
    return step;
  }
  LoadResult loaded = loadConfigText(step.text, path);
  step.diagnostics = std::move(loaded.diagnostics);
  if (!loaded.config) return step;
  step.config = std::move(loaded.config);
  const std::string name = std::filesystem::path(path).filename().string();
  // A camera without "msaa" takes the profile's default, as far as the frame budget allows.
  report::MsaaChoice msaa = report::compileWithDefaultMsaa(
      *step.config, step.text, name, context.profile, context.builder, context.costs, context.jobs);
  step.config->camera.msaa = msaa.samples;
  step.compiled = std::move(msaa.compiled);
  if (!msaa.note.empty()) step.compiled->plan.skipped.push_back(msaa.note);
  if (!step.compiled->ok()) return step;
  step.report = report::buildReport(*step.config, name, *step.compiled, context.profile,
                                    context.builder, context.costs, context.jobs);
  if (context.backend)
    report::addBackendFigures(*step.report, *step.compiled, *context.backend, context.jobs);
  step.bundleBytes = bundle::writeBundle(step.compiled->bundle);
  return step;
}

}  // namespace jcf::session
