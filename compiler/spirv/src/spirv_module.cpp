#include "spirv_module.hpp"

namespace jcf::spirv::detail {

std::string Instruction::stringAt(size_t index) const {
  std::string s;
  for (size_t i = index; i < operands.size(); ++i) {
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((operands[i] >> (8 * b)) & 0xffu);
      if (c == '\0') return s;
      s += c;
    }
  }
  return s;
}

bool forEachInstruction(const Words& words, const std::function<void(const Instruction&)>& fn) {
  constexpr size_t kHeaderWords = 5;
  if (words.size() < kHeaderWords || words[0] != 0x07230203u) return false;
  Instruction inst;
  for (size_t i = kHeaderWords; i < words.size();) {
    const uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) return false;
    inst.opcode = words[i] & 0xffffu;
    inst.offset = i;
    inst.operands.assign(words.begin() + static_cast<std::ptrdiff_t>(i + 1),
                         words.begin() + static_cast<std::ptrdiff_t>(i + count));
    fn(inst);
    i += count;
  }
  return true;
}

}  // namespace jcf::spirv::detail
