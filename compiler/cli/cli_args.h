#pragma once
// Command-line parsing for jcfc: the first stage of its pipeline.

#include <optional>
#include <string>
#include <vector>

#include "cli/compile_command.h"
#include "cli/inspect_command.h"
#include "serve/serve_command.h"

namespace jcf::cli {

enum class Command { Help, Version, Check, Compile, Inspect, Serve };

struct CheckOptions {
  std::vector<std::string> files;
  bool json = false;
  bool summary = false;
  bool warningsAsErrors = false;
};

struct Args {
  Command command = Command::Help;
  std::string helpFor;  // Help: the command whose help is asked for; "" for all
  CheckOptions check;
  CompileOptions compile;
  InspectOptions inspect;
  serve::ServeOptions serve;
};

struct ArgsResult {
  std::optional<Args> args;
  std::string error;  // usage error, when args is empty
};

ArgsResult parseArgs(const std::vector<std::string>& argv);

}  // namespace jcf::cli
