// Reflection of a (specialized) SPIR-V stage with SPIRV-Cross: plain structs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

// A stage input/output (vertex attributes are the vertex stage's inputs).
struct InterfaceVariable {
  std::string name;
  uint32_t location = 0;
  bool hasLocation = false;
  std::string type;               // GLSL spelling: "vec4", "mat3", "int"
  uint32_t arraySize = 0;         // 0: not an array
  bool relaxedPrecision = false;  // mediump/lowp in the source
  bool flat = false;              // `flat` interpolation
  uint32_t locationCount = 1;     // locations used (matrix columns x array size)
};

struct BlockMember {
  std::string name;
  std::string type;
  uint32_t offset = 0;  // std140 byte offset
  uint32_t size = 0;    // declared size in bytes
  uint32_t arraySize = 0;
  uint32_t arrayStride = 0;
  uint32_t matrixStride = 0;
};

struct UniformBlock {
  std::string name;          // block name: glGetUniformBlockIndex(program, name)
  std::string instanceName;  // may be empty
  uint32_t size = 0;         // declared size in bytes
  uint32_t binding = 0;      // binding glslang assigned; ESSL 300 drops it
  std::vector<BlockMember> members;
};

// A default-block (non-opaque) uniform: glUniform* by name.
struct PlainUniform {
  std::string name;
  std::string type;
  uint32_t arraySize = 0;
  uint32_t location = 0;  // SPIR-V location; ESSL 300 drops it
};

struct Sampler {
  std::string name;
  std::string type;      // "sampler2D", "samplerCube", ...
  uint32_t binding = 0;  // texture unit to use: glUniform1i(loc(name), binding)
  uint32_t arraySize = 0;
};

struct Reflection {
  Stage stage = Stage::Vertex;
  std::vector<InterfaceVariable> inputs;    // sorted by location, then name
  std::vector<InterfaceVariable> outputs;   // sorted by location, then name
  std::vector<PlainUniform> uniforms;       // sorted by name
  std::vector<UniformBlock> uniformBlocks;  // sorted by name
  std::vector<Sampler> samplers;            // sorted by binding, then name
  // SPIRV-Cross drops layout(binding) for ESSL 300: every sampler and
  // uniform block here must be bound by name at load time
  // (glUniform1i / glUniformBlockBinding). Sorted.
  std::vector<std::string> bindByName;
};

Result<Reflection> reflect(const Words& words);

}  // namespace jcf::spirv
