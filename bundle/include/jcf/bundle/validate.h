#pragma once
// Semantic checks of a Bundle that the byte layout cannot express: enum values, unique names,
// every index in range (programs, targets, samplers, light slots), exactly one output target,
// the noise target and texture, uniform value sizes and meaning arguments. The reader runs
// them; the compiler runs them before writing. (Whether the bundle can execute on ES 3.0 is a
// separate, deeper check.)

#include <cstddef>
#include <string>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// The most GLSL one stage of a program may hold. The largest jcfc writes is 115 KB (a
// 256-sample SSAO kernel, unrolled; the paper styles' largest is 8.6 KB). A driver's compile and
// link time grows faster than the source (llvmpipe: 2.3 s for a 350 KB fragment shader of
// 25,000 float declarations, 89 s for 4.4 MB), so a hostile bundle is refused here rather than
// stalling the app in glLinkProgram (docs/runtime.md "Input limits" has the figure at the limit).
inline constexpr std::size_t kMaxStageSourceBytes = 256 * 1024;

// Returns "" when `bundle` is consistent, otherwise the first problem found, e.g.
// "pass 3 'ssao.apply': input 1 names sampler 4, program 'x' has 2". The order: sourceName,
// enum values, lights, targets (and noise), programs, passes.
std::string validateBundle(const Bundle& bundle);

}  // namespace jcf::bundle
