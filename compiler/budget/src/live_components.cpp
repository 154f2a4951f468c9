#include "live_components.h"

#include <glslang/SPIRV/GLSL.std.450.h>

#include <glslang/SPIRV/spirv.hpp>
#include <vector>

namespace jcf::budget::detail {

namespace {

class Liveness {
 public:
  explicit Liveness(const Module& m) : m_(m) {}

  std::map<std::uint32_t, ComponentMask> run() {
    std::vector<const Insn*> order;
    for (const auto& [fid, fn] : m_.functions)
      for (const auto& b : fn.blocks)
        for (const Insn* in : b.body) order.push_back(in);
    // A value a phi reads may be read on a later iteration: keep it whole.
    for (const Insn* in : order)
      if (in->op == spv::OpPhi)
        for (std::uint32_t i = 3; i < in->count; i += 2) markAll(in->w[i]);
    for (auto it = order.rbegin(); it != order.rend(); ++it) propagate(**it);
    return live_;
  }

 private:
  std::uint32_t components(std::uint32_t id) const {
    auto t = m_.typeOf.find(id);
    return t == m_.typeOf.end() ? 1 : detail::components(m_, t->second);
  }
  ComponentMask all(std::uint32_t id) const {
    const std::uint32_t n = components(id);
    return n >= 32 ? ~0u : (1u << n) - 1u;
  }
  void mark(std::uint32_t id, ComponentMask mask) {
    if (mask != 0 && m_.def.count(id) != 0) live_[id] |= mask;
  }
  void markAll(std::uint32_t id) { mark(id, all(id)); }
  bool isScalar(std::uint32_t id) const { return components(id) == 1; }

  void markOperands(const Insn& in, std::uint32_t first, ComponentMask mask) {
    for (std::uint32_t i = first; i < in.count; ++i) mark(in.w[i], isScalar(in.w[i]) ? 1u : mask);
  }

  static bool componentwise(std::uint32_t op) {
    switch (op) {
      case spv::OpFAdd:
      case spv::OpFSub:
      case spv::OpFMul:
      case spv::OpFDiv:
      case spv::OpFMod:
      case spv::OpFRem:
      case spv::OpFNegate:
      case spv::OpIAdd:
      case spv::OpISub:
      case spv::OpIMul:
      case spv::OpSNegate:
      case spv::OpVectorTimesScalar:
      case spv::OpSelect:
      case spv::OpConvertFToU:
      case spv::OpConvertFToS:
      case spv::OpConvertSToF:
      case spv::OpConvertUToF:
      case spv::OpFConvert:
      case spv::OpBitcast:
      case spv::OpCopyObject:
      case spv::OpLogicalAnd:
      case spv::OpLogicalOr:
      case spv::OpLogicalNot:
      case spv::OpBitwiseAnd:
      case spv::OpBitwiseOr:
      case spv::OpBitwiseXor:
      case spv::OpNot:
      case spv::OpShiftLeftLogical:
      case spv::OpShiftRightLogical:
      case spv::OpShiftRightArithmetic:
        return true;
      default:
        return (op >= spv::OpFOrdEqual && op <= spv::OpFUnordGreaterThanEqual) ||
               (op >= spv::OpIEqual && op <= spv::OpSLessThanEqual);
    }
  }

  static bool componentwiseExt(std::uint32_t inst) {
    switch (inst) {
      case GLSLstd450Length:
      case GLSLstd450Distance:
      case GLSLstd450Normalize:
      case GLSLstd450Cross:
      case GLSLstd450Reflect:
      case GLSLstd450Refract:
      case GLSLstd450FaceForward:
      case GLSLstd450Determinant:
      case GLSLstd450MatrixInverse:
      case GLSLstd450Modf:
      case GLSLstd450ModfStruct:
      case GLSLstd450FrexpStruct:
        return false;
      default:
        return inst < GLSLstd450PackSnorm4x8;  // the per-component math functions
    }
  }

  void propagate(const Insn& in) {
    const bool hasResult = in.id != 0 && in.type != 0;
    const ComponentMask mask = hasResult && live_.count(in.id) ? live_.at(in.id) : 0;
    if (hasResult && mask == 0 && in.op != spv::OpFunctionCall) return;  // never read
    switch (in.op) {
      case spv::OpCompositeExtract: {
        const std::uint32_t base = in.operand(3);
        if (in.count == 5 && !isScalar(base) && components(base) <= 4)
          mark(base, 1u << in.operand(4));
        else
          markAll(base);
        return;
      }
      case spv::OpVectorShuffle: {
        const std::uint32_t a = in.operand(3), b = in.operand(4);
        const std::uint32_t na = components(a);
        for (std::uint32_t j = 0; j + 5 < in.count; ++j) {
          if ((mask & (1u << j)) == 0) continue;
          const std::uint32_t s = in.operand(5 + j);
          if (s == 0xFFFFFFFFu) continue;
          if (s < na)
            mark(a, 1u << s);
          else
            mark(b, 1u << (s - na));
        }
        return;
      }
      case spv::OpCompositeConstruct: {
        std::uint32_t at = 0;
        for (std::uint32_t i = 3; i < in.count; ++i) {
          const std::uint32_t part = in.w[i], n = components(part);
          const ComponentMask window = n >= 32 ? ~0u : ((1u << n) - 1u);
          mark(part, (mask >> at) & window);
          at += n;
        }
        return;
      }
      case spv::OpMatrixTimesVector:
        markAll(in.operand(3));
        markAll(in.operand(4));
        return;
      case spv::OpExtInst:
        if (componentwiseExt(in.operand(4))) {
          markOperands(in, 5, mask);
          return;
        }
        for (std::uint32_t i = 5; i < in.count; ++i) markAll(in.w[i]);
        return;
      default:
        break;
    }
    if (componentwise(in.op)) {
      markOperands(in, 3, mask);
      return;
    }
    // Anything else (stores, samples, dot, calls, branches) reads its operands whole.
    const std::uint32_t first = (in.type != 0 ? 1u : 0u) + (in.id != 0 ? 1u : 0u) + 1u;
    for (std::uint32_t i = first; i < in.count; ++i)
      if (m_.def.count(in.w[i]) != 0) markAll(in.w[i]);
  }

  const Module& m_;
  std::map<std::uint32_t, ComponentMask> live_;
};

}  // namespace

std::map<std::uint32_t, ComponentMask> liveComponents(const Module& m) { return Liveness(m).run(); }

}  // namespace jcf::budget::detail
