// Restores RelaxedPrecision that SPIRV-Tools 2023.1 drops on instructions it
// creates: loop-unroll copies (upstream #5902) and fold rules (e.g. the
// x*c + y -> Fma merge).
#pragma once

#include <cstdint>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv::detail {

// Every instruction with a result id >= |firstNewId| was created by the
// optimizer. Such an instruction with a float (or sampler) result gets RelaxedPrecision
// when (a) it is a value-forwarding or float arithmetic op, a GLSL.std.450
// call, or a texture sample, (b) every non-constant value operand is
// RelaxedPrecision (for a sample: the sampler), i.e. the GLSL rule "an
// operation has the highest precision of its operands", and (c) no
// instruction of the same kind that glslang wrote (id < firstNewId) is highp
// in the same situation (a highp op with only mediump operands means the
// source converted to highp: the copies must stay highp too).
// Nothing that depends on a highp value is ever relaxed.
// Returns the number of decorations added.
// |evidence|, when given, is an earlier form of the same module (e.g. before
// unrolling, when the loop body is still there once); its highp-with-mediump
// -operands arithmetic counts for (c) too. Fma counts as FMul/FAdd.
size_t restoreRelaxedPrecision(Words& words, uint32_t firstNewId, const Words* evidence = nullptr);

}  // namespace jcf::spirv::detail
