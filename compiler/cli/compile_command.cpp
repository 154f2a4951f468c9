#include "cli/compile_command.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>
#include <sstream>

#include "cli/backend_setup.h"
#include "cli/compile_jobs.h"
#include "cli/depfile.h"
#include "jcf/budget/profile.h"
#include "jcf/diagnostics_json.h"
#include "jcf/fileio/atomic_write.h"
#include "pipeline/compile_config.h"
#include "report/budget_report.h"
#include "session/compile_setup.h"
#include "session/compile_step.h"

namespace jcf::cli {
namespace {

bool writeOutput(const std::string& path, const std::vector<std::uint8_t>& bytes,
                 std::span<const std::string> inputs, std::ostream& err) {
  if (std::string e = fileio::writeFileAtomically(path, bytes, inputs); !e.empty()) {
    err << "jcfc: " << e << "\n";
    return false;
  }
  return true;
}

bool writeReports(const CompileJob& job, const report::BudgetReport& r,
                  std::span<const std::string> inputs, std::ostream& err) {
  for (const auto& path : job.reports) {
    std::string text = reportFormatOf(path) == ReportFormat::Json
                           ? report::renderJson(r).dump(2) + "\n"
                           : report::renderMarkdown(r);
    if (!writeOutput(path, std::vector<std::uint8_t>(text.begin(), text.end()), inputs, err))
      return false;
  }
  return true;
}

std::filesystem::path canonicalOf(const std::string& path) {
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::path(path) : canonical;
}

// Every output may be written and none is an input, another output or the variant cache's
// directory (which the cache would fill before the output failed): checked before any work, so
// a bad name is a usage error and nothing is written.
std::string checkOutputs(const std::vector<CompileJob>& jobs, std::span<const std::string> inputs,
                         const std::string& cacheDir) {
  const std::filesystem::path cache =
      cacheDir.empty() ? std::filesystem::path() : canonicalOf(cacheDir);
  std::vector<std::filesystem::path> seen;
  for (const CompileJob& job : jobs) {
    std::vector<std::string> outputs{job.output};
    outputs.insert(outputs.end(), job.reports.begin(), job.reports.end());
    if (!job.depfile.empty()) outputs.push_back(job.depfile);
    for (const auto& path : outputs) {
      if (std::string e = fileio::checkOutputPath(path, inputs); !e.empty()) return e;
      const std::filesystem::path canonical = canonicalOf(path);
      if (!cache.empty() && (canonical == cache || canonical.parent_path() == cache))
        return path + " is in the variant cache's directory " + cacheDir +
               ": write outputs elsewhere, or give --cache-dir another directory";
      for (const auto& other : seen)
        if (other == canonical)
          return path + " is named twice as an output (-o, --report, --depfile)";
      seen.push_back(canonical);
    }
  }
  return {};
}

void printPlan(const CompileJob& job, const pipeline::CompileOutput& compiled, std::size_t bytes,
               std::ostream& out) {
  const bundle::Bundle& b = compiled.bundle;
  // Not yet "-> OUT": whether it is written depends on the budget, printed after this.
  out << job.config << ": a bundle of " << bytes << " bytes: " << b.passes.size() << " passes, "
      << b.programs.size() << " programs, " << b.targets.size() << " targets\n";
  for (const auto& pass : b.passes) {
    out << "  pass " << pass.name << ": ";
    if (pass.kind == bundle::PassKind::Resolve)
      out << pass.resolves.size() << " multisample resolve(s)\n";
    else
      out << b.programs.at(pass.program).name << "\n";
  }
  for (const auto& program : compiled.programs)
    for (const auto& alias : program.aliases)
      out << "  identical variants: " << alias << " is stored as " << program.name << "\n";
  for (const auto& skipped : compiled.plan.skipped) out << "  skipped: " << skipped << "\n";
}

void printOrigins(const pipeline::CompileOutput& compiled, std::ostream& out) {
  for (const auto& [name, fromCache] : compiled.programsFromCache)
    out << "  program " << name << ": " << (fromCache ? "from the cache" : "compiled") << "\n";
}

struct CompileRun {
  const CompileOptions& options;
  const std::string& profileFile;
  const session::CompileContext& context;
};

// One config: load -> compile -> budget (compile_step.cpp), then write. Returns 0 when its
// bundle is written; its JCF diagnostics are printed (text) and left in `diagnostics`.
int compileOne(const CompileJob& job, const CompileRun& run, Diagnostics& diagnostics,
               std::ostream& out, std::ostream& err) {
  session::CompileStep step = session::compileFile(job.config, run.context);
  diagnostics = step.diagnostics;
  if (!run.options.json) err << formatText(step.diagnostics);
  if (!step.config) return 1;
  if (run.options.warningsAsErrors && step.diagnostics.count(Severity::Warning) > 0) {
    err << job.config << ": error: " << step.diagnostics.count(Severity::Warning)
        << " warning(s) with --warnings-as-errors: " << job.output << " not written\n";
    return 1;
  }
  if (!step.compiled->ok()) {
    err << spirv::formatDiagnostics(step.compiled->diagnostics);
    err << job.config << ": error: compilation failed (a compiler bug: please report it "
        << "with this JCF); " << job.output << " not written\n";
    return 1;
  }
  const std::vector<std::string> inputs{job.config, run.profileFile};
  const report::BudgetReport& budgetReport = *step.report;
  const std::vector<std::uint8_t>& bytes = step.bundleBytes;
  if (!run.options.quiet) printPlan(job, *step.compiled, bytes.size(), out);
  if (run.options.verbose) printOrigins(*step.compiled, out);
  out << report::renderText(budgetReport);
  for (const auto& failure : report::backendFailures(budgetReport))
    err << job.config << ": warning: --backend " << budgetReport.backend.backend << ": "
        << "bifrost_compiler failed on " << failure << "; no Mesa figures for it\n";
  if (!writeReports(job, budgetReport, inputs, err)) return 1;
  if (!budgetReport.pass()) {
    for (const auto& m : budgetReport.overMessages) err << job.config << ": error: " << m << "\n";
    err << job.config << ": error: over budget: " << job.output << " not written\n";
    return 1;
  }
  if (bytes.empty()) {
    err << "jcfc: the bundle exceeds the format's 32-bit sizes: " << job.output << " not written\n";
    return 1;
  }
  if (!writeOutput(job.output, bytes, inputs, err)) return 1;
  if (!job.depfile.empty()) {
    const std::string text = depfileText(job.output, inputs);
    if (!writeOutput(job.depfile, std::vector<std::uint8_t>(text.begin(), text.end()), inputs, err))
      return 1;
  }
  if (!run.options.quiet) out << job.config << ": wrote " << job.output << "\n";
  return 0;
}

// --json: one config's entry of {"files": [...]}, as check --json writes it, with whether its
// bundle was written and every other error line (budget, reports, the write) under "errors".
nlohmann::ordered_json jsonEntry(const CompileJob& job, int status, bool warningsAsErrors,
                                 const Diagnostics& diagnostics, const std::string& errorText) {
  nlohmann::ordered_json errors = nlohmann::ordered_json::array();
  std::istringstream lines(errorText);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) errors.push_back(line);
  return {{"file", job.config},
          {"valid", diagnostics.count(Severity::Error) == 0 &&
                        !(warningsAsErrors && diagnostics.count(Severity::Warning) > 0)},
          {"written", status == 0},
          {"diagnostics", toJson(diagnostics)},
          {"errors", errors}};
}

int compileAll(const std::vector<CompileJob>& jobs, const CompileRun& run, std::ostream& out,
               std::ostream& err) {
  int status = 0;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const CompileJob& job : jobs) {
    Diagnostics diagnostics;
    if (!run.options.json) {
      status = std::max(status, compileOne(job, run, diagnostics, out, err));
      continue;
    }
    std::ostringstream ignored, errors;
    const int one = compileOne(job, run, diagnostics, ignored, errors);
    files.push_back(jsonEntry(job, one, run.options.warningsAsErrors, diagnostics, errors.str()));
    status = std::max(status, one);
  }
  if (run.options.json)
    out << nlohmann::ordered_json{{"files", files}}.dump(
               2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
        << "\n";
  return status;
}

}  // namespace

int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err) {
  CompileJobs planned = planJobs(options);
  if (!planned.error.empty()) {
    err << "jcfc: " << planned.error << "\n";
    return 2;
  }
  const std::string profileFile = session::profilePath(options.profile);
  std::vector<std::string> inputs{profileFile};
  for (const auto& job : planned.jobs) inputs.push_back(job.config);
  if (options.configs.size() > 1) {
    std::error_code ec;
    std::filesystem::create_directories(options.output, ec);
    if (ec) {
      err << "jcfc: cannot create the output directory " << options.output << ": " << ec.message()
          << "\n";
      return 2;
    }
  }
  if (std::string e = checkOutputs(planned.jobs, inputs, options.noCache ? "" : options.cacheDir);
      !e.empty()) {
    err << "jcfc: " << e << "\n";
    return 2;
  }
  budget::ProfileResult profile = budget::loadProfile(profileFile);
  if (!profile.ok()) {
    err << "jcfc: --profile " << options.profile << ": " << profile.error() << "\n";
    return 2;
  }
  std::unique_ptr<cache::VariantCache> cache = session::openCache(
      {options.cacheDir, options.noCache, options.cacheMaxMegabytes, options.verbose}, out);
  // One builder for every config: its memo and the disk cache serve them all.
  variants::ProgramBuilder builder(cache.get());
  report::CostMemo costs;
  // One backend for every config: a program they share goes through Mesa once.
  const BackendSession backend = setUpBackend(options, profile.profile(), err);
  const session::CompileContext context{profile.profile(), builder, costs,
                                        session::threadCount(options.jobs), &backend.choice};
  const CompileRun run{options, profileFile, context};
  const int status = compileAll(planned.jobs, run, out, err);
  if (cache) {
    cache->evictIfOverLimit();
    session::reportCache(*cache, options.verbose, out, err);
  }
  return status;
}

}  // namespace jcf::cli
