// Restores RelaxedPrecision that SPIRV-Tools 2023.1 drops on instructions it
// creates: loop-unroll copies (upstream #5902) and fold rules (e.g. the
// x*c + y -> Fma merge).
#pragma once

#include <cstdint>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv::detail {

// Every instruction with a result id >= |firstNewId| was created by the
// optimizer. Such an instruction with a float (or sampler) result gets
// RelaxedPrecision when it is a texture sample whose sampler is relaxed
// (GLSL: a sample has the sampler's precision), a load of a relaxed
// variable, or data movement (extract/shuffle/construct/copy/phi/select)
// whose non-constant inputs are all relaxed (lossless).
// Arithmetic is never relaxed here: after mem2reg a highp op fed by mediump
// values (`highp float h = m; h * h`) cannot be told from a mediump op that
// lost its decoration, and guessing wrong puts highp work at mediump.
// |evidence| (an earlier form of the module) is consulted for arithmetic
// kinds kept highp; with arithmetic excluded it only matters if that rule is
// widened again. Returns the number of decorations added.
size_t restoreRelaxedPrecision(Words& words, uint32_t firstNewId, const Words* evidence = nullptr);

}  // namespace jcf::spirv::detail
