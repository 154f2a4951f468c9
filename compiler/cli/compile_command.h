#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace jcf::cli {

struct CompileOptions {
  std::string config;
  std::string output;                 // bundle path
  std::string profile = "mid-range";  // budget profile: a name in configs/budgets/ or a path
  std::vector<std::string> reports;   // --report FILE.json / FILE.md
  bool quiet = false;                 // no pass list (the budget table is still printed)
};

// Validates, plans, specializes and writes the bundle atomically; returns the exit status.
int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jcf::cli
