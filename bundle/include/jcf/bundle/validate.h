#pragma once
// Semantic checks of a Bundle that the byte layout cannot express: unique names, names that
// passes refer to, value sizes. The reader runs them; the compiler can run them before writing.

#include <string>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// Returns "" when `bundle` is consistent, otherwise the first problem found, e.g.
// "pass 3 'ssao' names unknown program 'x'".
std::string validateBundle(const Bundle& bundle);

}  // namespace jcf::bundle
