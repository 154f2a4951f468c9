#include "cli/cli_args.h"

namespace jcf::cli {

std::string usageText() {
  return R"(jcfc - the JCF shader-permutation compiler

Usage:
  jcfc check [--json] [--summary] [--warnings-as-errors] FILE...
  jcfc --help | help
  jcfc --version

Commands:
  check     Parse and validate JSON config files (JCF). Prints every problem at once as
            FILE:LINE:COLUMN: error|warning: /json/pointer: what is wrong
            FILE:LINE:COLUMN: note: how to fix it
            --json                 print {"files": [{"file", "valid", "diagnostics": [...]}]}
                                   instead (the format is documented in docs/jcf.md)
            --summary              for each valid file, print what it configures with every
                                   default filled in (text; with --json, the full model)
            --warnings-as-errors   a file with warnings is invalid

Exit status:
  0  every file is valid (warnings allowed)
  1  at least one file has errors
  2  usage error (unknown command or option, no file given)

The JCF format is documented in docs/jcf.md.
)";
}

ArgsResult parseArgs(const std::vector<std::string>& argv) {
  ArgsResult result;
  if (argv.empty()) {
    result.error = "no command given";
    return result;
  }
  const std::string& command = argv[0];
  Args args;
  if (command == "--help" || command == "-h" || command == "help") {
    args.command = Command::Help;
  } else if (command == "--version") {
    args.command = Command::Version;
  } else if (command == "check") {
    args.command = Command::Check;
    bool optionsEnded = false;
    for (std::size_t i = 1; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (!optionsEnded && a == "--") {
        optionsEnded = true;
      } else if (!optionsEnded && a == "--json") {
        args.check.json = true;
      } else if (!optionsEnded && a == "--summary") {
        args.check.summary = true;
      } else if (!optionsEnded && a == "--warnings-as-errors") {
        args.check.warningsAsErrors = true;
      } else if (!optionsEnded && a.size() > 1 && a[0] == '-') {
        result.error = "unknown option '" + a + "' for check";
        return result;
      } else {
        args.check.files.push_back(a);
      }
    }
    if (args.check.files.empty()) {
      result.error = "check needs at least one FILE";
      return result;
    }
  } else {
    result.error = "unknown command '" + command + "'";
    return result;
  }
  result.args = args;
  return result;
}

}  // namespace jcf::cli
