#pragma once

#include <iosfwd>

#include "cli/cli_args.h"

namespace jcf::cli {

// Validates every file ("-": `in`): diagnostics on `err`, a verdict line per file (or with
// --json the whole document) on `out`. Returns the exit status (0 valid, 1 errors).
int runCheck(const CheckOptions& options, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace jcf::cli
