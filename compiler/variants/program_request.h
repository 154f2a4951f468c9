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

// A uniform the runtime feeds each frame, as the planner means it. `target` names the target a
// TexelSize meaning measures; `lightSlot` the light of a light meaning.
struct FrameUniform {
  std::string name;
  bundle::UniformMeaning meaning = bundle::UniformMeaning::ModelView;
  std::string target;
  std::uint32_t lightSlot = 0;
};

// Specialization constants by their name in the uber-shader source; the builder looks the
// constant_id up in each stage's SPIR-V, so ids are written only in shader_src/.
using Constants = std::map<std::string, spirv::SpecValue>;

struct ProgramRequest {
  std::string name;                          // unique in the bundle, e.g. "atom.school"
  std::string vertexShader;                  // path under shader_src/, e.g. "surface/atom.vert"
  std::string fragmentShader;                // e.g. "surface/surface.frag"
  Constants constants;                       // each stage takes the ones it declares
  spirv::Defines defines;                    // generated constant tables (kernels, weights)
  std::vector<bundle::UniformValue> values;  // uniforms set once after linking
  // Every uniform the runtime may have to feed, with its meaning; after specialization the
  // program keeps those it still reads, and any other uniform it reads is a compiler bug.
  std::vector<FrameUniform> frameUniforms;
  std::string variantKey;  // human-readable: what was specialized
  std::string jcfShader;   // the JCF shader definition it comes from ("" = the lights' shadows)
};

}  // namespace jcf::variants
