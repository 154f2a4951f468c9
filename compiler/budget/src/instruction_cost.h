#pragma once
// What one SPIR-V instruction costs on each pipe of a Valhall-class Mali core (private). The
// rules follow what Mesa's Valhall backend makes of the same GLSL (docs/budget.md, "Counting
// rules"): the unit of each instruction from Valhall's ISA, fp16 pairs packed into one
// register, a multiply feeding one add fused, negate/abs/saturate free as modifiers, work on
// constants folded away, uniforms preloaded, varyings on the interpolator.

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "jcf/budget/cost.h"
#include "live_components.h"
#include "module.h"

namespace jcf::budget::detail {

class InstructionCosts {
 public:
  InstructionCosts(const Module& m, Stage stage);

  // Cost of |in|; |callee| gives the cost of a called function. Counts into |sc| (texture
  // samples, varying and uniform loads). Stateful: a varying, an attribute or a precision
  // conversion is charged at its first use only, as the backend loads and converts it once.
  PipeCounts cost(const Insn& in, StageCost& sc,
                  const std::function<PipeCounts(std::uint32_t)>& callee);

  std::uint32_t comps(std::uint32_t type) const { return components(m_, type); }
  std::uint32_t compsOfId(std::uint32_t id) const;
  const Type* type(std::uint32_t id) const;
  std::uint32_t storageOf(std::uint32_t pointerId) const;  // 0 if unknown
  std::uint32_t rootVariable(std::uint32_t pointerId) const;
  bool isOpaque(std::uint32_t typeId) const;

 private:
  bool isConstant(std::uint32_t id) const { return constant_.count(id) != 0; }
  bool relaxed(std::uint32_t id) const { return m_.relaxed.count(id) != 0; }
  // The value of a float constant (a composite whose components are all equal gives it).
  std::optional<float> floatConstant(std::uint32_t id) const;
  // Registers written for |n| components: fp16 pairs share one.
  double words(const Insn& in, double n) const;
  double nontrivialComponents(const Insn& in, double n, std::initializer_list<float> trivial) const;
  PipeCounts constantMoves(const Insn& in);
  PipeCounts arithmetic(const Insn& in, double n);
  PipeCounts extInst(const Insn& in, double n);
  PipeCounts load(const Insn& in, StageCost& sc);
  PipeCounts store(const Insn& in);
  PipeCounts conversions(const Insn& in);
  bool fusedIntoFma(const Insn& in) const;
  void findConstants();
  void splitVertexShader();
  bool storesPosition(const Insn& store) const;
  void countUses();

  const Module& m_;
  Stage stage_;
  std::set<std::uint32_t> constant_;                 // ids whose value the backend knows
  std::map<std::uint32_t, ComponentMask> live_;      // components read of each value
  std::map<std::uint32_t, std::uint32_t> uses_;      // id -> times used as an operand
  std::map<std::uint32_t, std::uint32_t> soleUser_;  // id used once -> the user's opcode
  std::set<std::uint64_t> charged_;                  // variables loaded, values converted
  std::set<std::uint32_t> materialized_;             // constants moved into registers
  double unpushedShare_ = 0;  // of the stage's uniform words, the share beyond the push space
  std::set<std::uint32_t> positionAttributes_, varyingAttributes_;  // vertex inputs read
};

}  // namespace jcf::budget::detail
