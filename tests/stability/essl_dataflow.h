#pragma once
// A small data-flow view of one emitted GLSL ES 3.00 stage (SPIRV-Cross output: one main, SSA
// style temporaries), enough to ask which mediump values carry positions or depth.

#include <string>
#include <vector>

namespace jcf::stability {

// Mediump (or lowp) variables a position or depth goes through, each with the reason:
//  - anything gl_Position or gl_FragDepth is computed from;
//  - values computed from a position source (highp inputs and uniforms, gl_FragCoord, a depth
//    texture sample) that reach a texture coordinate or a comparison;
//  - a depth or shadow sampler that is not declared highp.
// Empty when the stage keeps all of that in highp.
std::vector<std::string> mediumpPositionValues(const std::string& source);

}  // namespace jcf::stability
