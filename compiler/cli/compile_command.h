#pragma once

#include <iosfwd>
#include <string>

namespace jcf::cli {

struct CompileOptions {
  std::string config;
  std::string output;  // bundle path
};

// Validates, plans, specializes and writes the bundle atomically; returns the exit status.
int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jcf::cli
