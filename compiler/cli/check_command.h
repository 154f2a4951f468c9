#pragma once

#include <iosfwd>

#include "cli/cli_args.h"

namespace jcf::cli {

// Validates every file; returns the process exit status (0 valid, 1 errors).
int runCheck(const CheckOptions& options, std::ostream& out);

}  // namespace jcf::cli
