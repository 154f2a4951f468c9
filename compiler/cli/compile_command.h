#pragma once
// `jcfc compile`: load -> compile (plan, specialize, reconcile, assemble, prove) -> budget ->
// write. Nothing is written before every stage has run.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace jcf::cli {

enum class ReportFormat { Json, Markdown };

// The report format a --report file name asks for (.json or .md), or nullopt.
std::optional<ReportFormat> reportFormatOf(const std::string& path);

struct CompileOptions {
  std::string config;
  std::string output;                 // bundle path
  std::string profile = "mid-range";  // budget profile: a name in configs/budgets/ or a path
  std::vector<std::string> reports;   // --report FILE.json / FILE.md (checked by parseArgs)
  bool quiet = false;                 // no pass list (the budget table is still printed)
  int jobs = 0;                       // threads (-j); 0 = one per hardware thread
};

// Runs the pipeline; returns the exit status (0 written, 1 error or over budget, 2 usage).
int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jcf::cli
