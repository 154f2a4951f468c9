#pragma once
// Semantic checks of a Bundle that the byte layout cannot express: enum values, unique names,
// every index in range (programs, targets, samplers, light slots), exactly one output target,
// the noise target and texture, uniform value sizes and meaning arguments. The reader runs
// them; the compiler runs them before writing. (Whether the bundle can execute on ES 3.0 is a
// separate, deeper check.)

#include <string>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// Returns "" when `bundle` is consistent, otherwise the first problem found, e.g.
// "pass 3 'ssao.apply': input 1 names sampler 4, program 'x' has 2". The order: sourceName,
// enum values, lights, targets (and noise), programs, passes.
std::string validateBundle(const Bundle& bundle);

}  // namespace jcf::bundle
