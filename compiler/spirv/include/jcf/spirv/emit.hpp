// SPIR-V -> GLSL ES 3.00 text with SPIRV-Cross.
#pragma once

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

// Emits `#version 300 es`. Default precision is highp for float and int in
// both stages; values decorated RelaxedPrecision (declared mediump/lowp in
// the source) come out `mediump`. layout(location) is kept on vertex inputs
// and fragment outputs; varyings are matched by name; layout(binding) is
// dropped by SPIRV-Cross for ESSL 300, so samplers and uniform blocks must
// be bound by name (see Reflection::bindByName).
TextResult emitEssl300(const Words& words, Stage stage);

}  // namespace jcf::spirv
