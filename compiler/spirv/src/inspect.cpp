#include "jcf/spirv/inspect.hpp"

#include <algorithm>
#include <map>
#include <spirv-tools/libspirv.hpp>

#include "spirv_module.hpp"

namespace jcf::spirv {

std::vector<SpecConstantInfo> listSpecConstants(const Words& words) {
  std::vector<SpecConstantInfo> out;
  std::map<uint32_t, uint32_t> specIdOf;  // result id -> SpecId
  std::map<uint32_t, SpecType> typeOf;    // type id -> scalar kind
  std::map<uint32_t, std::string> names;
  struct Pending {
    uint32_t resultId, typeId, bits;
  };
  std::vector<Pending> constants;
  const bool ok = detail::forEachInstruction(words, [&](const detail::Instruction& inst) {
    switch (inst.opcode) {
      case detail::kOpName:
        if (inst.operands.size() >= 2) names[inst.operands[0]] = inst.stringAt(1);
        break;
      case detail::kOpDecorate:
        if (inst.operands.size() >= 3 && inst.operands[1] == detail::kDecorationSpecId) {
          specIdOf[inst.operands[0]] = inst.operands[2];
        }
        break;
      case detail::kOpTypeBool:
        if (!inst.operands.empty()) typeOf[inst.operands[0]] = SpecType::Bool;
        break;
      case detail::kOpTypeInt:
        if (inst.operands.size() >= 3 && inst.operands[1] == 32) {
          typeOf[inst.operands[0]] = inst.operands[2] != 0 ? SpecType::Int32 : SpecType::UInt32;
        }
        break;
      case detail::kOpTypeFloat:
        if (inst.operands.size() >= 2 && inst.operands[1] == 32) {
          typeOf[inst.operands[0]] = SpecType::Float32;
        }
        break;
      case detail::kOpSpecConstantTrue:
      case detail::kOpSpecConstantFalse:
        if (inst.operands.size() >= 2) {
          constants.push_back({inst.operands[1], inst.operands[0],
                               inst.opcode == detail::kOpSpecConstantTrue ? 1u : 0u});
        }
        break;
      case detail::kOpSpecConstant:
        if (inst.operands.size() >= 3) {
          constants.push_back({inst.operands[1], inst.operands[0], inst.operands[2]});
        }
        break;
      default:
        break;
    }
  });
  if (!ok) return {};
  for (const Pending& c : constants) {
    auto sid = specIdOf.find(c.resultId);
    if (sid == specIdOf.end()) continue;
    SpecConstantInfo info;
    info.specId = sid->second;
    info.resultId = c.resultId;
    auto t = typeOf.find(c.typeId);
    info.type = t == typeOf.end() ? SpecType::Other : t->second;
    auto n = names.find(c.resultId);
    if (n != names.end()) info.name = n->second;
    info.defaultBits = c.bits;
    out.push_back(std::move(info));
  }
  std::sort(out.begin(), out.end(), [](const SpecConstantInfo& a, const SpecConstantInfo& b) {
    return a.specId < b.specId;
  });
  return out;
}

bool containsSpecConstants(const Words& words) {
  bool found = false;
  detail::forEachInstruction(words, [&](const detail::Instruction& inst) {
    if (inst.opcode >= detail::kOpSpecConstantTrue && inst.opcode <= detail::kOpSpecConstantOp) {
      found = true;
    }
  });
  return found;
}

std::string disassemble(const Words& words) {
  if (words.empty()) return {};
  spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
  std::string text;
  if (!tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES)) return {};
  return text;
}

size_t countOpcode(const Words& words, uint32_t opcode) {
  size_t n = 0;
  detail::forEachInstruction(words, [&](const detail::Instruction& inst) {
    if (inst.opcode == opcode) ++n;
  });
  return n;
}

}  // namespace jcf::spirv
