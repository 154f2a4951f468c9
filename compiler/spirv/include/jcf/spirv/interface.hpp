// Vertex/fragment interface: pruning and matching.
#pragma once

#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

// Call after the fragment stage is specialized and optimized (its unread
// inputs are then gone). Every vertex output that the fragment stage no
// longer reads (matched by name, as ES 3.0 links by name; its locations
// are then the ones dropped) loses its stores and its declaration, and the
// vertex stage is optimized again so the work feeding it disappears too.
// gl_Position, gl_PointSize and the other built-ins are always kept.
// Finally checkStageInterfaces runs; its errors are in the diagnostics.
SpirvResult removeUnusedVertexOutputs(const Words& vertexWords, const Words& fragmentWords);

// Every fragment input needs a vertex output with the same name, type,
// array size, location and interpolation (flat). Mismatches are errors;
// vertex outputs nobody reads are warnings.
std::vector<Diagnostic> checkStageInterfaces(const Words& vertexWords, const Words& fragmentWords);

}  // namespace jcf::spirv
