// Helpers for the post-effect shader tests: load a shader of shader_src/post, build one
// variant through the whole jcf_spirv chain and check it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "jcf/spirv/types.hpp"

namespace jcf::post::test {

std::string readShader(std::string_view fileName);

size_t countOccurrences(std::string_view text, std::string_view needle);
bool contains(std::string_view text, std::string_view needle);

// One built variant: the specialized fragment stage, the pruned fullscreen.vert and their ESSL.
struct Variant {
  spirv::Words fragmentWords;
  spirv::Words vertexWords;
  std::string fragmentEssl;
  std::string vertexEssl;
};

// compile -> specialize -> removeUnusedVertexOutputs(fullscreen.vert) -> checkStageInterfaces
// -> emitEssl300 + checkEssl300 for both stages; every step's errors fail the current test
// (ADD_FAILURE) with the diagnostics and the text.
Variant buildVariant(std::string_view fragmentFile, const spirv::Defines& defines,
                     const std::map<uint32_t, spirv::SpecValue>& spec);

// Lines of |essl| that contain |needle|.
std::string linesWith(std::string_view essl, std::string_view needle);

}  // namespace jcf::post::test
