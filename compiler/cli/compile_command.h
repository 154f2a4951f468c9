#pragma once
// `jcfc compile`: load -> compile (plan, specialize, reconcile, assemble, prove) -> budget ->
// write. Nothing is written before every stage has run.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace jcf::cli {

enum class ReportFormat { Json, Markdown };

// The report format a --report file name asks for (.json or .md), or nullopt.
std::optional<ReportFormat> reportFormatOf(const std::string& path);

struct CompileOptions {
  std::vector<std::string> configs;
  // One config: the bundle path. Several: a directory, which gets STEM.bundle for each.
  std::string output;
  std::string profile = "mid-range";  // budget profile: a name in configs/budgets/ or a path
  // --report FILE.json / FILE.md (checked by parseArgs); with several configs only the
  // extension counts: each config's report is DIR/STEM.report.json or .md.
  std::vector<std::string> reports;
  // --depfile FILE: with the bundle, a Make-style depfile naming every file the compile read
  // (the JCF, the profile), for Ninja and CMake's DEPFILE. One CONFIG only.
  std::string depfile;
  bool quiet = false;             // no pass list (the budget table is still printed)
  bool verbose = false;           // say which programs came from the variant cache
  bool json = false;              // diagnostics and errors as JSON on stdout, nothing else there
  bool warningsAsErrors = false;  // a JCF with warnings gets no bundle (as jcfc check)
  int jobs = 0;                   // threads (-j); 0 = one per hardware thread
  std::string cacheDir;           // --cache-dir; "" = the default (XDG cache directory)
  bool noCache = false;           // --no-cache
  std::uint64_t cacheMaxMegabytes = 512;
  // --backend mesa-valhall[=PATH]: Mesa's figures beside the model's (docs/budget.md).
  std::string backend;             // "" or "mesa-valhall"
  std::string backendTool;         // PATH, "" = look in the usual places
  int backendTimeoutSeconds = 60;  // --backend-timeout, per program
};

// Runs the pipeline; returns the exit status (0 written, 1 error or over budget, 2 usage).
int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jcf::cli
