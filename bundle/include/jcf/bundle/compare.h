#pragma once
// Field-by-field comparison of bundles, for round-trip tests and tools. Floats compare by bit
// pattern, so a NaN equals the same NaN and 0.0 differs from -0.0, exactly what the file stores.

#include <optional>
#include <string>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// nullopt when equal, otherwise the path of the first differing field with both values, e.g.
// "programs[1].values[0].data[3]: 0.5 vs 0.25".
std::optional<std::string> firstDifference(const Bundle& a, const Bundle& b);

}  // namespace jcf::bundle
