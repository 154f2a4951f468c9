// Small read-only queries on a SPIR-V module (no library needed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv {

enum class SpecType { Bool, Int32, UInt32, Float32, Other };

// One OpSpecConstant{True,False,} that carries a SpecId decoration.
struct SpecConstantInfo {
  uint32_t specId = 0;
  uint32_t resultId = 0;
  SpecType type = SpecType::Other;
  std::string name;          // OpName, may be empty
  uint32_t defaultBits = 0;  // raw literal word (bool: 0/1)
};

// All layout(constant_id = N) constants in |words|, sorted by specId.
// Malformed input yields an empty list.
std::vector<SpecConstantInfo> listSpecConstants(const Words& words);

// True when any OpSpecConstant{True,False,,Composite,Op} remains.
bool containsSpecConstants(const Words& words);

// Human-readable SPIR-V assembly (for tests and debugging); empty string
// when the module cannot be disassembled.
std::string disassemble(const Words& words);

// Number of instructions with opcode |opcode| (SPIR-V numbering).
size_t countOpcode(const Words& words, uint32_t opcode);

}  // namespace jcf::spirv
