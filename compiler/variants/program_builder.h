#pragma once
// Builds one specialized program: both stages compiled (cached per source and defines),
// specialized with the JCF's constants, the vertex stage pruned to what the fragment stage
// still reads, the interfaces checked against each other, then emitted as GLSL ES 3.00,
// re-checked by glslang as ESSL 300, and reflected for the bundle.

#include <map>
#include <string>
#include <tuple>

#include "jcf/bundle/bundle.h"
#include "jcf/spirv/types.hpp"
#include "variants/program_request.h"

namespace jcf::variants {

struct BuiltProgram {
  bundle::Program program;
  spirv::Words vertexSpirv;  // final, specialized
  spirv::Words fragmentSpirv;
};

struct StagePair {
  spirv::Words vertex, fragment;
};

class ProgramBuilder {
 public:
  spirv::Result<BuiltProgram> build(const ProgramRequest& request);
  // The same program without specialization: every spec constant of the uber-shaders becomes
  // a uniform (so its branches stay dynamic), then the same optimizer runs. Generated tables
  // (SSAO kernel, Gaussian taps) stay as they are. The budget report's baseline.
  spirv::Result<StagePair> buildUnspecialized(const ProgramRequest& request);

 private:
  spirv::SpirvResult compiled(spirv::Stage stage, const std::string& path,
                              const spirv::Defines& defines);
  std::map<std::tuple<int, std::string, spirv::Defines>, spirv::SpirvResult> cache_;
};

}  // namespace jcf::variants
