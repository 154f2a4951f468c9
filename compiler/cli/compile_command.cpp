#include "cli/compile_command.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <thread>

#include "cache/cache_location.h"
#include "cache/variant_cache.h"
#include "cli/compile_jobs.h"
#include "jcf/budget/profile.h"
#include "jcf/bundle/checksum.h"
#include "jcf/bundle/codec.h"
#include "jcf/fileio/atomic_write.h"
#include "jcf/fileio/read_file.h"
#include "jcf/spirv/versions.hpp"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"
#include "report/budget_report.h"
#include "shaders/embedded_shaders.h"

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

#ifndef JCF_VERSION
#define JCF_VERSION "0.0.0"
#endif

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

// Every output may be written and none is an input or another output: checked before any
// work, so a bad name is a usage error and nothing is written.
std::string checkOutputs(const std::vector<CompileJob>& jobs, std::span<const std::string> inputs) {
  std::vector<std::filesystem::path> seen;
  for (const CompileJob& job : jobs) {
    std::vector<std::string> outputs{job.output};
    outputs.insert(outputs.end(), job.reports.begin(), job.reports.end());
    for (const auto& path : outputs) {
      if (std::string e = fileio::checkOutputPath(path, inputs); !e.empty()) return e;
      std::error_code ec;
      std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
      if (ec) canonical = path;
      for (const auto& other : seen)
        if (other == canonical) return path + " is named twice as an output (-o, --report)";
      seen.push_back(canonical);
    }
  }
  return {};
}

void printPlan(const CompileJob& job, const pipeline::CompileOutput& compiled, std::size_t bytes,
               std::ostream& out) {
  const bundle::Bundle& b = compiled.bundle;
  out << job.config << " -> " << job.output << " (" << bytes << " bytes): " << b.passes.size()
      << " passes, " << b.programs.size() << " programs, " << b.targets.size() << " targets\n";
  for (const auto& pass : b.passes)
    out << "  pass " << pass.name << ": " << b.programs.at(pass.program).name << "\n";
  for (const auto& program : compiled.programs)
    for (const auto& alias : program.aliases)
      out << "  identical variants: " << alias << " is stored as " << program.name << "\n";
  for (const auto& skipped : compiled.plan.skipped) out << "  skipped: " << skipped << "\n";
}

void printOrigins(const pipeline::CompileOutput& compiled, std::ostream& out) {
  for (const auto& [name, fromCache] : compiled.programsFromCache)
    out << "  program " << name << ": " << (fromCache ? "from the cache" : "compiled") << "\n";
}

struct Session {
  const CompileOptions& options;
  const std::string& profileFile;
  const budget::Profile& profile;
  variants::ProgramBuilder& builder;
  report::CostMemo& costs;
  int jobs;
};

// One config: load -> compile -> budget -> write. Returns 0 when its bundle is written.
int compileOne(const CompileJob& job, const Session& session, std::ostream& out,
               std::ostream& err) {
  std::string text;
  if (std::string e = fileio::readFileLimited(job.config, kMaxDocumentBytes, text); !e.empty()) {
    err << job.config << ":1:1: error: " << e << "\n";
    return 1;
  }
  LoadResult loaded = loadConfigText(text, job.config);
  err << formatText(loaded.diagnostics);
  if (!loaded.config) return 1;
  const std::vector<std::string> inputs{job.config, session.profileFile};

  std::string name = std::filesystem::path(job.config).filename().string();
  pipeline::CompileOutput compiled =
      pipeline::compileConfig(*loaded.config, text, name, session.builder, session.jobs);
  if (!compiled.ok()) {
    err << spirv::formatDiagnostics(compiled.diagnostics);
    err << job.config << ": error: compilation failed (a compiler bug: please report it "
        << "with this JCF); " << job.output << " not written\n";
    return 1;
  }
  report::BudgetReport budgetReport =
      report::buildReport(*loaded.config, name, compiled, session.profile, session.builder,
                          session.costs, session.jobs);
  std::vector<std::uint8_t> bytes = bundle::writeBundle(compiled.bundle);
  if (!session.options.quiet) printPlan(job, compiled, bytes.size(), out);
  if (session.options.verbose) printOrigins(compiled, out);
  out << report::renderText(budgetReport);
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
  return 0;
}

// The uber-shaders are compiled into jcfc, so the executable's identity covers them already;
// their digest makes the dependency explicit (raw SHA-256 bytes: the identity is hashed).
std::string shaderSourcesDigest() {
  std::string all;
  for (std::string_view path : shaders::shaderPaths()) {
    all.append(path);
    all.push_back('\0');
    all.append(*shaders::findShaderSource(path));
    all.push_back('\0');
  }
  const auto digest =
      bundle::sha256(std::span(reinterpret_cast<const std::uint8_t*>(all.data()), all.size()));
  return std::string(digest.begin(), digest.end());
}

std::unique_ptr<cache::VariantCache> openCache(const CompileOptions& options, std::ostream& out) {
  if (options.noCache) return nullptr;
  std::optional<std::filesystem::path> dir;
  if (!options.cacheDir.empty())
    dir = options.cacheDir;
  else
    dir = cache::defaultCacheDirectory();
  auto identity = cache::compilerIdentity(
      JCF_VERSION, spirv::libraryVersions() + "; shader_src " + shaderSourcesDigest());
  if (!dir || !identity) {
    if (options.verbose)
      out << "variant cache: off (" << (dir ? "the executable cannot be examined" : "no HOME")
          << ")\n";
    return nullptr;
  }
  return std::make_unique<cache::VariantCache>(*dir, *identity, options.cacheMaxMegabytes << 20u);
}

void reportCache(const cache::VariantCache& cache, bool verbose, std::ostream& out,
                 std::ostream& err) {
  for (const std::string& w : cache.warnings()) err << "jcfc: warning: " << w << "\n";
  if (!verbose) return;
  const cache::CacheStats s = cache.stats();
  out << "variant cache " << cache.directory().string() << ": " << s.hits << " read, " << s.misses
      << " not there, " << s.stored << " stored, " << s.corrupt << " corrupt (rebuilt), "
      << s.evicted << " evicted\n";
}

}  // namespace

int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err) {
  CompileJobs planned = planJobs(options);
  if (!planned.error.empty()) {
    err << "jcfc: " << planned.error << "\n";
    return 2;
  }
  const std::string profileFile = profilePath(options.profile);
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
  if (std::string e = checkOutputs(planned.jobs, inputs); !e.empty()) {
    err << "jcfc: " << e << "\n";
    return 2;
  }
  budget::ProfileResult profile = budget::loadProfile(profileFile);
  if (!profile.ok()) {
    err << "jcfc: --profile " << options.profile << ": " << profile.error() << "\n";
    return 2;
  }
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::unique_ptr<cache::VariantCache> cache = openCache(options, out);
  // One builder for every config: its memo and the disk cache serve them all.
  variants::ProgramBuilder builder(cache.get());
  report::CostMemo costs;
  const Session session{options, profileFile, profile.profile(), builder, costs, jobs};
  int status = 0;
  for (const CompileJob& job : planned.jobs)
    status = std::max(status, compileOne(job, session, out, err));
  if (cache) {
    cache->evictIfOverLimit();
    reportCache(*cache, options.verbose, out, err);
  }
  return status;
}

}  // namespace jcf::cli
