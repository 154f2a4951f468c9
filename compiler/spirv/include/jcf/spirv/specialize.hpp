// Specialization constants -> plain constants, then optimization.
#pragma once

#include <map>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

// Sets the layout(constant_id) values in |values| (ids absent from the map
// keep their declared default), freezes every SpecId constant, folds the
// derived OpSpecConstantOp/Composite, then optimizes:
//   perf passes -> loop-unroll(full, [[unroll]] loops only) -> perf passes
//   -> (repeat perf passes until the module stops changing, at most 4 times)
//   -> restore RelaxedPrecision the optimizer dropped on samples, loads and
//      data movement (SPIRV-Tools #5902; arithmetic is left highp)
//   -> validate.
// Debug names are kept. Errors: ids that are not SpecIds of the module,
// value kinds that do not match the constant's type (int32<->uint32 is
// accepted when representable), invalid input, optimizer or validator
// failure. The result contains no OpSpecConstant* instruction.
SpirvResult specialize(const Words& words, const std::map<uint32_t, SpecValue>& values);

// Same pipeline without the set-default step: freezes all defaults.
// (Equivalent to specialize(words, {}).)
SpirvResult optimize(const Words& words);

}  // namespace jcf::spirv
