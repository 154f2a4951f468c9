#include "spirv_header.hpp"

#include <string>

#include "spirv_module.hpp"

namespace jcf::spirv::detail {
namespace {

constexpr size_t kHeaderWords = 5;
constexpr uint32_t kExecutionModelVertex = 0;
constexpr uint32_t kExecutionModelFragment = 4;

}  // namespace

Diagnostic spirvError(std::string message) {
  return Diagnostic{Severity::Error, "<spirv>", 0, 0, std::move(message)};
}

bool checkModuleHeader(const Words& words, std::string_view what, std::vector<Diagnostic>& out) {
  if (words.size() <= kHeaderWords || words[0] != 0x07230203u) {
    out.push_back(spirvError(std::string(what) + ": input is not a SPIR-V module" +
                             (words.empty() ? " (empty)" : "")));
    return false;
  }
  return true;
}

bool checkModuleStage(const Words& words, Stage stage, std::string_view what,
                      std::vector<Diagnostic>& out) {
  if (!checkModuleHeader(words, what, out)) return false;
  int entryPoints = 0;
  uint32_t model = ~0u;
  const bool wellFormed = forEachInstruction(words, [&](const Instruction& inst) {
    if (inst.opcode == kOpEntryPoint && !inst.operands.empty()) {
      ++entryPoints;
      model = inst.operands[0];
    }
  });
  if (!wellFormed) {
    out.push_back(spirvError(std::string(what) + ": truncated SPIR-V instruction stream"));
    return false;
  }
  const uint32_t expected =
      stage == Stage::Vertex ? kExecutionModelVertex : kExecutionModelFragment;
  if (entryPoints != 1 || model != expected) {
    out.push_back(
        spirvError(std::string(what) + ": expected one " + stageName(stage) + " entry point"));
    return false;
  }
  return true;
}

}  // namespace jcf::spirv::detail
