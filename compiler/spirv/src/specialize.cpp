#include "jcf/spirv/specialize.hpp"

#include <bit>
#include <limits>
#include <spirv-tools/optimizer.hpp>
#include <string>
#include <unordered_map>

#include "jcf/spirv/inspect.hpp"
#include "optimizer_run.hpp"
#include "precision_fixup.hpp"
#include "spirv_header.hpp"

namespace jcf::spirv {
namespace {

const char* typeName(SpecType t) {
  switch (t) {
    case SpecType::Bool:
      return "bool";
    case SpecType::Int32:
      return "int";
    case SpecType::UInt32:
      return "uint";
    case SpecType::Float32:
      return "float";
    case SpecType::Other:
      break;
  }
  return "unsupported type";
}

const char* valueKind(const SpecValue& v) {
  switch (v.index()) {
    case 0:
      return "bool";
    case 1:
      return "int32";
    case 2:
      return "uint32";
    default:
      return "float";
  }
}

// Converts |value| to the literal word for a constant of type |type|.
bool toBits(const SpecValue& value, SpecType type, uint32_t& bits) {
  switch (type) {
    case SpecType::Bool:
      if (const bool* b = std::get_if<bool>(&value)) {
        bits = *b ? 1u : 0u;
        return true;
      }
      return false;
    case SpecType::Int32:
      if (const int32_t* i = std::get_if<int32_t>(&value)) {
        bits = static_cast<uint32_t>(*i);
        return true;
      }
      if (const uint32_t* u = std::get_if<uint32_t>(&value)) {
        if (*u > static_cast<uint32_t>(std::numeric_limits<int32_t>::max())) return false;
        bits = *u;
        return true;
      }
      return false;
    case SpecType::UInt32:
      if (const uint32_t* u = std::get_if<uint32_t>(&value)) {
        bits = *u;
        return true;
      }
      if (const int32_t* i = std::get_if<int32_t>(&value)) {
        if (*i < 0) return false;
        bits = static_cast<uint32_t>(*i);
        return true;
      }
      return false;
    case SpecType::Float32:
      if (const float* f = std::get_if<float>(&value)) {
        bits = std::bit_cast<uint32_t>(*f);
        return true;
      }
      return false;
    case SpecType::Other:
      break;
  }
  return false;
}

void registerOptimization(spvtools::Optimizer& o) { o.RegisterPerformancePasses(); }

constexpr int kMaxExtraRounds = 4;

SpirvResult run(const Words& words, const std::map<uint32_t, SpecValue>& values) {
  SpirvResult result;
  auto& diags = result.diagnostics;
  if (!detail::checkModuleHeader(words, "specialize", diags)) return result;

  const std::vector<SpecConstantInfo> constants = listSpecConstants(words);
  std::unordered_map<uint32_t, std::vector<uint32_t>> bitsById;
  for (const auto& [id, value] : values) {
    const SpecConstantInfo* found = nullptr;
    for (const SpecConstantInfo& c : constants) {
      if (c.specId == id) found = &c;
    }
    if (found == nullptr) {
      diags.push_back(
          detail::spirvError("specialize: no specialization constant with "
                             "constant_id " +
                             std::to_string(id)));
      continue;
    }
    uint32_t bits = 0;
    if (!toBits(value, found->type, bits)) {
      diags.push_back(detail::spirvError(
          "specialize: constant_id " + std::to_string(id) + " (" + found->name + ") is " +
          typeName(found->type) + ", value given is " + valueKind(value) +
          (value.index() <= 2 && found->type != SpecType::Bool ? " out of range or mismatched"
                                                               : "")));
      continue;
    }
    bitsById[id] = {bits};
  }
  if (!result.ok()) return result;

  Words w = words;
  // 1. values, 2. freeze, 3. fold derived spec-constant expressions. Order
  // matters: freeze alone leaves `const bool _46 = (8 > 0);` and the dead
  // branch behind; the -O list contains neither freeze nor fold.
  if (!detail::runPasses(
          w,
          [&](spvtools::Optimizer& o) {
            if (!bitsById.empty()) {
              o.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(bitsById));
            }
            o.RegisterPass(spvtools::CreateFreezeSpecConstantValuePass());
            o.RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass());
          },
          "specialize", diags)) {
    return result;
  }
  // 4. perf passes; the result is kept as precision evidence (the loop body
  // is still there once, with glslang's precision choices).
  if (!detail::runPasses(w, registerOptimization, "optimize", diags)) return result;
  const Words beforeUnroll = w;
  // 5. full unroll of [[unroll]] loops (their trip count is a constant
  // now), perf passes again to clean up the unrolled bodies.
  if (!detail::runPasses(
          w,
          [](spvtools::Optimizer& o) {
            o.RegisterPass(spvtools::CreateLoopUnrollPass(true));
            o.RegisterPerformancePasses();
          },
          "optimize", diags)) {
    return result;
  }
  // 6. fixpoint-ish: the perf list again until nothing changes.
  for (int round = 0; round < kMaxExtraRounds; ++round) {
    Words next = w;
    if (!detail::runPasses(next, registerOptimization, "optimize", diags)) return result;
    if (next == w) break;
    w = std::move(next);
  }
  // 7. SPIRV-Tools 2023.1 drops RelaxedPrecision on the instructions it
  // creates (unrolled copies, #5902; fold-created Fma): put it back where
  // GLSL's precision rule says so. Ids >= the input's bound are new.
  detail::restoreRelaxedPrecision(w, words[3], &beforeUnroll);

  if (containsSpecConstants(w)) {
    diags.push_back(detail::spirvError("specialize: specialization constants remain"));
    return result;
  }
  if (!detail::validateModule(w, "specialize", diags)) return result;
  result.value = std::move(w);
  return result;
}

}  // namespace

SpirvResult specialize(const Words& words, const std::map<uint32_t, SpecValue>& values) {
  return run(words, values);
}

SpirvResult optimize(const Words& words) { return run(words, {}); }

}  // namespace jcf::spirv
