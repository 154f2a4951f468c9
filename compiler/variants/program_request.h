#pragma once
// What the frame planner asks the variant builder for: one program = two uber-shader stages
// plus the specialization that the JCF fixes. A plain value handed from stage to stage.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/spirv/types.hpp"

namespace jcf::variants {

struct ProgramRequest {
  std::string name;            // unique in the bundle, e.g. "atom.school"
  std::string vertexShader;    // path under shader_src/, e.g. "surface/atom.vert"
  std::string fragmentShader;  // e.g. "surface/surface.frag"
  // Shared by both stages; each stage takes the ids it declares (the same id means the same
  // decision in every uber-shader, see shader_src/README.md).
  std::map<std::uint32_t, spirv::SpecValue> constants;
  spirv::Defines defines;                    // generated constant tables (kernels, weights)
  std::vector<bundle::UniformValue> values;  // uniforms set once after linking
  std::vector<std::string> frameUniforms;    // uniforms the runtime feeds (documentation)
  std::string variantKey;                    // human-readable: what was specialized
  std::string jcfShader;  // the JCF shader definition it comes from ("" = the lights' shadows)
};

}  // namespace jcf::variants
