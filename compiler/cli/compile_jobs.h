#pragma once
// What one `jcfc compile` call writes: for each CONFIG its bundle and report paths. One config
// writes to -o and the --report names as given; several write DIR/STEM.bundle and
// DIR/STEM.report.EXT, where STEM is the config's file name without .json.

#include <string>
#include <vector>

#include "cli/compile_command.h"

namespace jcf::cli {

struct CompileJob {
  std::string config;
  std::string output;
  std::vector<std::string> reports;
  std::string depfile;  // --depfile (one CONFIG only), "" for none
};

struct CompileJobs {
  std::vector<CompileJob> jobs;
  std::string error;  // a usage error: two configs with one stem, -o not a directory
};

CompileJobs planJobs(const CompileOptions& options);

}  // namespace jcf::cli
