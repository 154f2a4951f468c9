// A tiny SPIR-V instruction walker: enough for scans and small rewrites.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::spirv::detail {

// SPIR-V opcodes / enums used by our own scans (spirv.hpp is not included
// in these files to keep the translation units lean).
inline constexpr uint32_t kOpName = 5;
inline constexpr uint32_t kOpEntryPoint = 15;
inline constexpr uint32_t kOpTypeBool = 20;
inline constexpr uint32_t kOpTypeInt = 21;
inline constexpr uint32_t kOpTypeFloat = 22;
inline constexpr uint32_t kOpSpecConstantTrue = 48;
inline constexpr uint32_t kOpSpecConstantFalse = 49;
inline constexpr uint32_t kOpSpecConstant = 50;
inline constexpr uint32_t kOpSpecConstantComposite = 51;
inline constexpr uint32_t kOpSpecConstantOp = 52;
inline constexpr uint32_t kOpDecorate = 71;
inline constexpr uint32_t kDecorationRelaxedPrecision = 0;
inline constexpr uint32_t kDecorationSpecId = 1;

struct Instruction {
  uint32_t opcode = 0;
  size_t offset = 0;               // index of the first word in the module
  std::vector<uint32_t> operands;  // words after the opcode word

  // Literal string starting at operand |index| (nul-terminated, packed).
  std::string stringAt(size_t index) const;
};

// Calls |fn| for each instruction after the header. Returns false (and
// stops) when the stream is not a well-formed SPIR-V module.
bool forEachInstruction(const Words& words, const std::function<void(const Instruction&)>& fn);

}  // namespace jcf::spirv::detail
