#pragma once
// Numbers as people read them in diagnostics, summaries and reports: the shortest decimal text
// that reads back as the same double (0.1, not 0.100000001490116).

#include <string>

namespace jcf {

std::string shortestNumber(double v);

}  // namespace jcf
