#include "cli/compile_command.h"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <span>
#include <thread>

#include "jcf/budget/profile.h"
#include "jcf/bundle/codec.h"
#include "jcf/fileio/atomic_write.h"
#include "jcf/fileio/read_file.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"
#include "report/budget_report.h"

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

#ifndef JCF_PROFILE_DIR
#define JCF_PROFILE_DIR "configs/budgets"
#endif

// NAME -> configs/budgets/NAME.json (next to the working directory, else the source tree);
// anything with a slash or ending in .json is a path.
std::string profilePath(const std::string& profile) {
  bool isPath = profile.find('/') != std::string::npos ||
                (profile.size() > 5 && profile.compare(profile.size() - 5, 5, ".json") == 0);
  if (isPath) return profile;
  std::string local = "configs/budgets/" + profile + ".json";
  if (std::filesystem::exists(local)) return local;
  // An installed jcfc (bin/jcfc) finds the profiles installed beside it in
  // share/jcf-render/budgets; a build-tree jcfc finds them in the source tree.
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share/jcf-render/budgets" / (profile + ".json");
    if (std::filesystem::exists(installed, error)) return installed.string();
  }
  return std::string(JCF_PROFILE_DIR) + "/" + profile + ".json";
}

bool writeReports(const CompileOptions& options, const report::BudgetReport& r,
                  std::span<const std::string> inputs, std::ostream& err) {
  for (const auto& path : options.reports) {
    std::string text = reportFormatOf(path) == ReportFormat::Json
                           ? report::renderJson(r).dump(2) + "\n"
                           : report::renderMarkdown(r);
    if (!writeOutput(path, std::vector<std::uint8_t>(text.begin(), text.end()), inputs, err))
      return false;
  }
  return true;
}

// Every output may be written and none is an input or another output: checked before any
// work, so a bad name is a usage error and nothing is written.
std::string checkOutputs(const CompileOptions& options, std::span<const std::string> inputs) {
  std::vector<std::string> outputs{options.output};
  outputs.insert(outputs.end(), options.reports.begin(), options.reports.end());
  std::vector<std::filesystem::path> seen;
  for (const auto& path : outputs) {
    if (std::string e = fileio::checkOutputPath(path, inputs); !e.empty()) return e;
    std::error_code ec;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    if (ec) canonical = path;
    for (const auto& other : seen)
      if (other == canonical) return path + " is named twice as an output (-o, --report)";
    seen.push_back(canonical);
  }
  return {};
}

void printPlan(const CompileOptions& options, const pipeline::CompileOutput& compiled,
               std::size_t bytes, std::ostream& out) {
  const bundle::Bundle& b = compiled.bundle;
  out << options.config << " -> " << options.output << " (" << bytes
      << " bytes): " << b.passes.size() << " passes, " << b.programs.size() << " programs, "
      << b.targets.size() << " targets\n";
  for (const auto& pass : b.passes)
    out << "  pass " << pass.name << ": " << b.programs.at(pass.program).name << "\n";
  for (const auto& program : compiled.programs)
    for (const auto& alias : program.aliases)
      out << "  identical variants: " << alias << " is stored as " << program.name << "\n";
  for (const auto& skipped : compiled.plan.skipped) out << "  skipped: " << skipped << "\n";
}

}  // namespace

int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err) {
  std::string text;
  if (std::string e = fileio::readFileLimited(options.config, kMaxDocumentBytes, text);
      !e.empty()) {
    err << options.config << ":1:1: error: " << e << "\n";
    return 1;
  }
  LoadResult loaded = loadConfigText(text, options.config);
  err << formatText(loaded.diagnostics);
  if (!loaded.config) return 1;
  const std::string profileFile = profilePath(options.profile);
  const std::vector<std::string> inputs{options.config, profileFile};
  if (std::string e = checkOutputs(options, inputs); !e.empty()) {
    err << "jcfc: " << e << "\n";
    return 2;
  }
  budget::ProfileResult profile = budget::loadProfile(profileFile);
  if (!profile.ok()) {
    err << "jcfc: --profile " << options.profile << ": " << profile.error() << "\n";
    return 2;
  }

  std::string name = std::filesystem::path(options.config).filename().string();
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pipeline::CompileOutput compiled = pipeline::compileConfig(*loaded.config, text, name, jobs);
  if (!compiled.ok()) {
    err << spirv::formatDiagnostics(compiled.diagnostics);
    err << options.config << ": error: compilation failed (a compiler bug: please report it "
        << "with this JCF); " << options.output << " not written\n";
    return 1;
  }
  report::BudgetReport budgetReport =
      report::buildReport(*loaded.config, name, compiled, profile.profile(), jobs);
  std::vector<std::uint8_t> bytes = bundle::writeBundle(compiled.bundle);
  if (!options.quiet) printPlan(options, compiled, bytes.size(), out);
  out << report::renderText(budgetReport);
  if (!writeReports(options, budgetReport, inputs, err)) return 1;
  if (!budgetReport.pass()) {
    for (const auto& m : budgetReport.overMessages)
      err << options.config << ": error: " << m << "\n";
    err << options.config << ": error: over budget: " << options.output << " not written\n";
    return 1;
  }
  if (bytes.empty()) {
    err << "jcfc: the bundle exceeds the format's 32-bit sizes: " << options.output
        << " not written\n";
    return 1;
  }
  if (!writeOutput(options.output, bytes, inputs, err)) return 1;
  return 0;
}

}  // namespace jcf::cli
