#include "instruction_cost.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>

#define SPV_ENABLE_UTILITY_CODE
#include <glslang/SPIRV/GLSL.std.450.h>

#include <glslang/SPIRV/spirv.hpp>

namespace jcf::budget::detail {

namespace {

PipeCounts fmaOps(double n) { return PipeCounts{.fma = n}; }
PipeCounts cvtOps(double n) { return PipeCounts{.cvt = n}; }

// Mali's push space: uniforms up to this many 32-bit words are preloaded into fast-access
// registers (Mesa's PAN_MAX_PUSH); beyond it the backend loads them from memory.
constexpr std::uint32_t kPushWords = 128;

bool isConstantOp(std::uint32_t op) {
  return op == spv::OpConstant || op == spv::OpConstantTrue || op == spv::OpConstantFalse ||
         op == spv::OpConstantComposite || op == spv::OpConstantNull || op == spv::OpUndef;
}

// Instructions whose value depends only on their operands (foldable when those are known).
bool isPure(std::uint32_t op) {
  switch (op) {
    case spv::OpLoad:
    case spv::OpStore:
    case spv::OpPhi:
    case spv::OpFunctionCall:
    case spv::OpVariable:
    case spv::OpAccessChain:
    case spv::OpInBoundsAccessChain:
    case spv::OpDPdx:
    case spv::OpDPdy:
    case spv::OpFwidth:
    case spv::OpSampledImage:
      return false;
    default:
      return !(op >= spv::OpImageSampleImplicitLod && op <= spv::OpImageQuerySamples) &&
             !(op >= spv::OpImageSparseSampleImplicitLod && op <= spv::OpImageSparseRead);
  }
}

// Index of the first id operand and whether words after the ids are literals.
std::uint32_t firstIdOperand(const Insn& in) {
  if (in.op == spv::OpExtInst) return 5;
  if (in.op == spv::OpStore) return 1;
  return (in.type != 0 ? 1u : 0u) + (in.id != 0 ? 1u : 0u) + 1u;
}

std::uint32_t lastIdOperand(const Insn& in) {
  if (in.op == spv::OpCompositeExtract) return 4;  // composite, then literal indices
  if (in.op == spv::OpVectorShuffle || in.op == spv::OpCompositeInsert) return 5;
  return in.count;
}

// The scalar constants of a constant: a composite's components, else the constant itself.
std::vector<std::uint32_t> constantParts(const Insn& constant) {
  if (constant.op != spv::OpConstantComposite) return {constant.id};
  return std::vector<std::uint32_t>(constant.w + 3, constant.w + constant.count);
}

bool isFmaUnit(std::uint32_t op) {
  return op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpFMul ||
         op == spv::OpVectorTimesScalar || op == spv::OpDot;
}

// Valhall's table of free immediates (ISA.xml's lut), as fp32 or as an exact fp16 half,
// either sign.
bool inImmediateTable(float v) {
  static constexpr float table[] = {0.0f, 1.0f,  0.1f,   0.318309886f, 0.693147182f, 3.14159274f,
                                    2.0f, 50.0f, 512.0f, 65535.0f,     0.5f,         0.25f,
                                    4.0f, 8.0f,  255.0f, 256.0f,       0.0078125f,   1.875f};
  const float a = std::fabs(v);
  return std::find(std::begin(table), std::end(table), a) != std::end(table);
}

bool isCompare(std::uint32_t op) {
  return (op >= spv::OpFOrdEqual && op <= spv::OpFUnordGreaterThanEqual) ||
         (op >= spv::OpIEqual && op <= spv::OpSLessThanEqual);
}

}  // namespace

InstructionCosts::InstructionCosts(const Module& m, Stage stage)
    : m_(m), stage_(stage), live_(liveComponents(m)) {
  findConstants();
  countUses();
  std::uint32_t uniformWords = 0;
  for (const auto& [var, sclass] : m_.variables) {
    if (sclass != spv::StorageClassUniform && sclass != spv::StorageClassUniformConstant) continue;
    const Type* pt = type(m_.typeOf.count(var) ? m_.typeOf.at(var) : 0);
    if (pt == nullptr || isOpaque(pt->elem) || m_.usedIds.count(var) == 0) continue;
    uniformWords += 4 * std::max(1u, (comps(pt->elem) + 3) / 4);
  }
  // Beyond the push space the backend loads what it could not push; which uniforms it pushes
  // is its choice, so each load costs the share of the uniform words left unpushed.
  unpushedShare_ = uniformWords > kPushWords
                       ? 1.0 - static_cast<double>(kPushWords) / static_cast<double>(uniformWords)
                       : 0.0;
  if (stage_ == Stage::Vertex) splitVertexShader();
}

bool InstructionCosts::storesPosition(const Insn& store) const {
  const std::uint32_t var = rootVariable(store.operand(1));
  if (m_.builtin.count(var) != 0) return m_.builtin.at(var) == spv::BuiltInPosition;
  const Type* pt = type(m_.typeOf.count(var) ? m_.typeOf.at(var) : 0);
  return pt != nullptr && m_.memberBuiltin.count({pt->elem, 0}) != 0;  // gl_PerVertex
}

// Valhall runs a vertex shader as two (IDVS): one computes the position, the other the
// varyings, each loading the attributes it needs. Finds the attributes of each.
void InstructionCosts::splitVertexShader() {
  for (const auto& [fid, fn] : m_.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        if (in->op != spv::OpStore || storageOf(in->operand(1)) != spv::StorageClassOutput)
          continue;
        std::set<std::uint32_t>& attributes =
            storesPosition(*in) ? positionAttributes_ : varyingAttributes_;
        std::set<std::uint32_t> seen;
        std::vector<std::uint32_t> stack{in->operand(2)};
        while (!stack.empty()) {
          const std::uint32_t id = stack.back();
          stack.pop_back();
          auto d = m_.def.find(id);
          if (!seen.insert(id).second || d == m_.def.end()) continue;
          const Insn& def = *d->second;
          if (def.op == spv::OpLoad && storageOf(def.operand(3)) == spv::StorageClassInput) {
            attributes.insert(rootVariable(def.operand(3)));
            continue;
          }
          for (std::uint32_t i = firstIdOperand(def); i < std::min(def.count, lastIdOperand(def));
               ++i)
            stack.push_back(def.w[i]);
        }
      }
}

void InstructionCosts::findConstants() {
  for (const Insn& in : m_.insns) {
    if (in.id == 0) continue;
    if (isConstantOp(in.op)) {
      constant_.insert(in.id);
      continue;
    }
    if (!isPure(in.op) || in.type == 0) continue;
    if (in.op == spv::OpExtInst && m_.glslExtSets.count(in.operand(3)) == 0) continue;
    bool known = true;
    for (std::uint32_t i = firstIdOperand(in); i < std::min(in.count, lastIdOperand(in)); ++i)
      known = known && isConstant(in.w[i]);
    if (known) constant_.insert(in.id);
  }
}

void InstructionCosts::countUses() {
  for (const auto& [fid, fn] : m_.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body)
        for (std::uint32_t i = firstIdOperand(*in); i < std::min(in->count, lastIdOperand(*in));
             ++i)
          if (m_.def.count(in->w[i]) != 0) {
            uses_[in->w[i]]++;
            soleUser_[in->w[i]] = in->op;
          }
  for (auto it = soleUser_.begin(); it != soleUser_.end();)
    it = uses_.at(it->first) == 1 ? std::next(it) : soleUser_.erase(it);
}

std::uint32_t InstructionCosts::compsOfId(std::uint32_t id) const {
  auto it = m_.typeOf.find(id);
  return it == m_.typeOf.end() ? 1 : comps(it->second);
}

const Type* InstructionCosts::type(std::uint32_t id) const {
  auto it = m_.types.find(id);
  return it == m_.types.end() ? nullptr : &it->second;
}

std::uint32_t InstructionCosts::storageOf(std::uint32_t pointerId) const {
  auto t = m_.typeOf.find(pointerId);
  if (t == m_.typeOf.end()) return 0;
  const Type* pt = type(t->second);
  return pt != nullptr && pt->kind == TypeKind::Pointer ? pt->storage : 0;
}

std::uint32_t InstructionCosts::rootVariable(std::uint32_t pointerId) const {
  for (int guard = 0; guard < 64; ++guard) {
    auto d = m_.def.find(pointerId);
    if (d == m_.def.end()) return 0;
    const Insn& in = *d->second;
    if (in.op == spv::OpVariable) return in.id;
    if (in.op == spv::OpAccessChain || in.op == spv::OpInBoundsAccessChain ||
        in.op == spv::OpPtrAccessChain || in.op == spv::OpCopyObject)
      pointerId = in.operand(3);
    else
      return 0;
  }
  return 0;
}

bool InstructionCosts::isOpaque(std::uint32_t typeId) const {
  const Type* t = type(typeId);
  while (t != nullptr && t->kind == TypeKind::Array) t = type(t->elem);
  return t != nullptr && (t->kind == TypeKind::Image || t->kind == TypeKind::SampledImage ||
                          t->kind == TypeKind::Sampler);
}

std::optional<float> InstructionCosts::floatConstant(std::uint32_t id) const {
  auto d = m_.def.find(id);
  if (d == m_.def.end()) return std::nullopt;
  if (d->second->op == spv::OpConstantNull) return 0.0f;
  if (d->second->op == spv::OpConstantComposite) {
    std::optional<float> all;
    for (std::uint32_t i = 3; i < d->second->count; ++i) {
      const auto e = floatConstant(d->second->w[i]);
      if (!e || (all && *all != *e)) return std::nullopt;
      all = e;
    }
    return all;
  }
  auto c = m_.constants.find(id);
  if (c == m_.constants.end()) return std::nullopt;
  float f;
  std::memcpy(&f, &c->second, sizeof f);
  return f;
}

// Components of a two-operand op left to compute when one operand is a constant: a component
// whose constant is in |trivial| (x*0, x*1, x+0) is folded by the backend.
double InstructionCosts::nontrivialComponents(const Insn& in, double n,
                                              std::initializer_list<float> trivial) const {
  for (std::uint32_t i : {3u, 4u}) {
    auto d = m_.def.find(in.operand(i));
    if (d == m_.def.end() || !isConstant(d->first)) continue;
    const std::vector<std::uint32_t> parts = constantParts(*d->second);
    double left = 0;
    for (std::uint32_t part : parts) {
      const auto f = floatConstant(part);
      const bool folds = f && std::find(trivial.begin(), trivial.end(), *f) != trivial.end();
      left += folds ? 0.0 : 1.0;
    }
    // A scalar operand of a vector op applies to every component.
    return parts.size() == 1 ? (left > 0 ? n : 0.0) : std::min(n, left);
  }
  return n;
}

// Float constants outside Valhall's table of immediates are moved into a register first
// (IADD_IMM on the CVT unit), once per distinct value; x + c has its own FADD_IMM form.
PipeCounts InstructionCosts::constantMoves(const Insn& in) {
  PipeCounts c;
  if (in.op == spv::OpFAdd || in.op == spv::OpFSub) return c;
  for (std::uint32_t i = firstIdOperand(in); i < std::min(in.count, lastIdOperand(in)); ++i) {
    auto d = m_.def.find(in.w[i]);
    if (d == m_.def.end() || !isConstant(d->first)) continue;
    const std::vector<std::uint32_t> parts = constantParts(*d->second);
    for (std::uint32_t part : parts) {
      const auto f = floatConstant(part);
      if (!f || inImmediateTable(*f)) continue;
      std::uint32_t bits;
      std::memcpy(&bits, &*f, sizeof bits);
      if (materialized_.insert(bits & 0x7fffffffu).second) c.cvt += 1;
    }
  }
  return c;
}

double InstructionCosts::words(const Insn& in, double n) const {
  return relaxed(in.id) ? std::ceil(n / 2) : n;
}

// A multiply whose only use is this add becomes one FMA with it: the add is free.
bool InstructionCosts::fusedIntoFma(const Insn& in) const {
  if (in.op != spv::OpFAdd && in.op != spv::OpFSub) return false;
  for (std::uint32_t i : {3u, 4u}) {
    auto d = m_.def.find(in.operand(i));
    if (d == m_.def.end() || isConstant(d->first)) continue;
    const std::uint32_t op = d->second->op;
    if ((op == spv::OpFMul || op == spv::OpVectorTimesScalar) && uses_.count(d->first) &&
        uses_.at(d->first) == 1 && relaxed(d->first) == relaxed(in.id))
      return true;
  }
  return false;
}

// fp32 <-> fp16 conversions where a value meets an operation of the other precision; each
// value is converted once per direction, a component at a time.
PipeCounts InstructionCosts::conversions(const Insn& in) {
  PipeCounts c;
  const bool toHalf = in.op == spv::OpStore ? false : relaxed(in.id);
  for (std::uint32_t i = firstIdOperand(in); i < std::min(in.count, lastIdOperand(in)); ++i) {
    const std::uint32_t v = in.w[i];
    auto d = m_.def.find(v);
    if (d == m_.def.end() || isConstant(v) || d->second->type == 0) continue;
    const Type* t = type(d->second->type);
    while (t != nullptr && t->kind == TypeKind::Vector) t = type(t->elem);
    if (t == nullptr || t->kind != TypeKind::Float) continue;
    if (relaxed(v) == toHalf) continue;
    const std::uint64_t key = (std::uint64_t{v} << 1) | (toHalf ? 1u : 0u);
    if (!charged_.insert(key).second) continue;
    const double n = compsOfId(v);
    c.cvt += n;  // one conversion per component, whichever way
  }
  return c;
}

PipeCounts InstructionCosts::arithmetic(const Insn& in, double n) {
  const double w = words(in, n);
  switch (in.op) {
    case spv::OpFNegate:
    case spv::OpBitcast:
    case spv::OpLogicalNot:
      return {};  // source modifiers / reinterpretation
    case spv::OpFAdd:
    case spv::OpFSub:
      if (fusedIntoFma(in)) return {};
      return fmaOps(words(in, nontrivialComponents(in, n, {0.0f})));
    case spv::OpFMul:
    case spv::OpVectorTimesScalar:
      return fmaOps(words(in, nontrivialComponents(in, n, {0.0f, 1.0f, -1.0f})));
    case spv::OpMatrixTimesScalar:
      return fmaOps(w);
    case spv::OpDot:
      return fmaOps(words(in, nontrivialComponents(in, compsOfId(in.operand(3)), {0.0f})));
    case spv::OpMatrixTimesVector:  // live rows times the columns
      return fmaOps(words(in, n * compsOfId(in.operand(4))));
    case spv::OpVectorTimesMatrix:
      return fmaOps(words(in, compsOfId(in.operand(4))));
    case spv::OpMatrixTimesMatrix: {
      const Type* b = type(m_.typeOf.count(in.operand(4)) ? m_.typeOf.at(in.operand(4)) : 0);
      const double k = b != nullptr ? comps(b->elem) : 4;
      return fmaOps(w * k);
    }
    case spv::OpOuterProduct:
      return fmaOps(w);
    case spv::OpFDiv:
      // a * rcp(b); a known divisor folds to a multiply. RCP is never packed.
      if (isConstant(in.operand(4))) return fmaOps(w);
      return PipeCounts{.fma = w, .sfu = n};
    case spv::OpFMod:
    case spv::OpFRem:
      return PipeCounts{.fma = 2 * w, .cvt = w, .sfu = n};  // x - y * floor(x * rcp(y))
    case spv::OpIAdd:
    case spv::OpISub:
    case spv::OpSNegate:
    case spv::OpSelect:
    case spv::OpLogicalAnd:
    case spv::OpLogicalOr:
    case spv::OpLogicalEqual:
    case spv::OpLogicalNotEqual:
    case spv::OpIsNan:
    case spv::OpIsInf:
    case spv::OpAny:
    case spv::OpAll:
      return cvtOps(w);
    case spv::OpIMul:
    case spv::OpShiftLeftLogical:
    case spv::OpShiftRightLogical:
    case spv::OpShiftRightArithmetic:
    case spv::OpBitwiseAnd:
    case spv::OpBitwiseOr:
    case spv::OpBitwiseXor:
    case spv::OpNot:
      return PipeCounts{.sfu = n};  // IMUL and the LSHIFT_* group run on the SFU
    case spv::OpSDiv:
    case spv::OpUDiv:
    case spv::OpSMod:
    case spv::OpUMod:
    case spv::OpSRem:
      return PipeCounts{.fma = 2 * n, .cvt = 3 * n, .sfu = 2 * n};  // float reciprocal, fix-up
    case spv::OpConvertFToU:
    case spv::OpConvertFToS:
    case spv::OpConvertSToF:
    case spv::OpConvertUToF:
    case spv::OpUConvert:
    case spv::OpSConvert:
    case spv::OpFConvert:
    case spv::OpQuantizeToF16:
      return cvtOps(w);
    case spv::OpDPdx:
    case spv::OpDPdy:
      return PipeCounts{.fma = w, .sfu = n};  // CLPER the neighbour, subtract
    case spv::OpFwidth:
      return PipeCounts{.fma = 3 * w, .sfu = 2 * n};
    default:
      break;
  }
  if (isCompare(in.op)) {
    // A compare whose only use is a select is the condition of that CSEL.
    auto user = soleUser_.find(in.id);
    if (user != soleUser_.end() && user->second == spv::OpSelect) return {};
    return cvtOps(words(in, std::max<double>(n, compsOfId(in.operand(3)))));
  }
  return {};
}

PipeCounts InstructionCosts::extInst(const Insn& in, double n) {
  const std::uint32_t arg0 = in.operand(5);
  const double a = compsOfId(arg0);
  const double w = words(in, n);
  // Transcendentals run in fp32 (Mesa widens fp16 ones) and one lane at a time.
  const PipeCounts widen = relaxed(in.id) ? cvtOps(n + std::ceil(n / 2)) : PipeCounts{};
  auto plus = [](PipeCounts x, const PipeCounts& y) { return x += y; };
  auto operandIsFmaResult = [&](std::uint32_t id) {
    auto d = m_.def.find(id);
    return d != m_.def.end() && isFmaUnit(d->second->op) && uses_.count(id) && uses_.at(id) == 1;
  };
  auto isConstantValue = [&](std::uint32_t id, float value) {
    const auto f = floatConstant(id);
    return f && *f == value;
  };
  switch (in.operand(4)) {
    case GLSLstd450FAbs:
    case GLSLstd450SAbs:
      return {};  // source modifier
    case GLSLstd450Round:
    case GLSLstd450RoundEven:
    case GLSLstd450Trunc:
    case GLSLstd450Floor:
    case GLSLstd450Ceil:
    case GLSLstd450UMin:
    case GLSLstd450SMin:
    case GLSLstd450UMax:
    case GLSLstd450SMax:
    case GLSLstd450FindILsb:
    case GLSLstd450FindSMsb:
    case GLSLstd450FindUMsb:
    case GLSLstd450Step:
      return cvtOps(w);
    case GLSLstd450FMin:
    case GLSLstd450NMin:
      return cvtOps(w);
    case GLSLstd450FMax:
    case GLSLstd450NMax:
      // max(x, 0) of an FMA result is its .clamp_0_inf output modifier.
      if ((isConstantValue(in.operand(6), 0.0f) && operandIsFmaResult(in.operand(5))) ||
          (isConstantValue(in.operand(5), 0.0f) && operandIsFmaResult(in.operand(6))))
        return {};
      return cvtOps(w);
    case GLSLstd450FClamp:
    case GLSLstd450NClamp:
      if (isConstantValue(in.operand(6), 0.0f) && isConstantValue(in.operand(7), 1.0f))
        return operandIsFmaResult(in.operand(5)) ? PipeCounts{} : fmaOps(w);  // saturate
      return cvtOps(2 * w);
    case GLSLstd450UClamp:
    case GLSLstd450SClamp:
      return cvtOps(2 * w);
    case GLSLstd450Fract:
      return PipeCounts{.fma = w, .cvt = w};  // x - floor(x)
    case GLSLstd450FSign:
    case GLSLstd450SSign:
      return PipeCounts{.fma = w, .cvt = 2 * w};
    case GLSLstd450Radians:
    case GLSLstd450Degrees:
    case GLSLstd450Fma:
      return fmaOps(w);
    case GLSLstd450FMix:
      return fmaOps(2 * w);
    case GLSLstd450SmoothStep: {
      const bool knownEdges = isConstant(in.operand(5)) && isConstant(in.operand(6));
      return PipeCounts{.fma = 4 * w, .sfu = knownEdges ? 0.0 : n};
    }
    case GLSLstd450Modf:
    case GLSLstd450ModfStruct:
      return PipeCounts{.fma = w, .cvt = w};
    case GLSLstd450Exp2:
      return plus(PipeCounts{.fma = n, .cvt = n, .sfu = n}, widen);  // scale, F32_TO_S32, FEXP
    case GLSLstd450Exp:
      return plus(PipeCounts{.fma = n, .cvt = n, .sfu = n}, widen);  // the scale takes log2(e)
    case GLSLstd450Log2:
    case GLSLstd450Log:
      return plus(PipeCounts{.fma = 2 * n, .cvt = 2 * n, .sfu = n}, widen);  // FREXPE, FLOGD
    case GLSLstd450Pow:
      return plus(PipeCounts{.fma = 3 * n, .cvt = 3 * n, .sfu = 2 * n}, widen);
    case GLSLstd450InverseSqrt:
      return PipeCounts{.sfu = n};
    case GLSLstd450Sqrt:
      return PipeCounts{.sfu = 2 * n};  // rcp(rsq(x))
    case GLSLstd450Sin:
    case GLSLstd450Cos:
      return plus(PipeCounts{.fma = 5 * n, .sfu = 2 * n}, widen);  // tables + polynomial
    case GLSLstd450Tan:
      return plus(PipeCounts{.fma = 11 * n, .sfu = 5 * n}, widen);
    case GLSLstd450Asin:
    case GLSLstd450Acos:
    case GLSLstd450Atan:
      return plus(PipeCounts{.fma = 6 * n, .cvt = n, .sfu = 2 * n}, widen);
    case GLSLstd450Atan2:
      return plus(PipeCounts{.fma = 8 * n, .cvt = 2 * n, .sfu = 2 * n}, widen);
    case GLSLstd450Sinh:
    case GLSLstd450Cosh:
    case GLSLstd450Tanh:
    case GLSLstd450Asinh:
    case GLSLstd450Acosh:
    case GLSLstd450Atanh:
      return plus(PipeCounts{.fma = 4 * n, .cvt = 2 * n, .sfu = 3 * n}, widen);
    case GLSLstd450Length:
      return PipeCounts{.fma = words(in, a), .sfu = 2};  // dot + sqrt
    case GLSLstd450Distance:
      return PipeCounts{.fma = 2 * words(in, a), .sfu = 2};
    case GLSLstd450Normalize:
      return PipeCounts{.fma = words(in, a) + w, .sfu = 1};  // dot + rsq + mul
    case GLSLstd450Cross:
      return fmaOps(2 * w);  // mul + fma per component
    case GLSLstd450FaceForward:
      return PipeCounts{.fma = words(in, a), .cvt = w + 1};
    case GLSLstd450Reflect:
      return fmaOps(2 * w + 1);
    case GLSLstd450Refract:
      return PipeCounts{.fma = 3 * w + 4, .cvt = w, .sfu = 2};
    case GLSLstd450Determinant:
      return fmaOps(a >= 16 ? 40 : (a >= 9 ? 12 : 3));
    case GLSLstd450MatrixInverse:
      return PipeCounts{.fma = a >= 16 ? 100.0 : (a >= 9 ? 30.0 : 6.0), .sfu = 1};
    case GLSLstd450PackHalf2x16:
    case GLSLstd450UnpackHalf2x16:
    case GLSLstd450PackUnorm2x16:
    case GLSLstd450PackSnorm2x16:
    case GLSLstd450UnpackUnorm2x16:
    case GLSLstd450UnpackSnorm2x16:
    case GLSLstd450PackUnorm4x8:
    case GLSLstd450PackSnorm4x8:
    case GLSLstd450UnpackUnorm4x8:
    case GLSLstd450UnpackSnorm4x8:
      return cvtOps(std::max(n, a));
    case GLSLstd450Frexp:
    case GLSLstd450FrexpStruct:
      return cvtOps(2 * w);
    case GLSLstd450Ldexp:
      return fmaOps(w);
    default:
      return fmaOps(w);
  }
}

PipeCounts InstructionCosts::load(const Insn& in, StageCost& sc) {
  if (isOpaque(in.type)) return {};
  const std::uint32_t sclass = storageOf(in.operand(3));
  const std::uint32_t var = rootVariable(in.operand(3));
  if (sclass == spv::StorageClassInput) {
    sc.varyingLoads++;
    sc.varyingComponents += comps(in.type);
    if (!charged_.insert(std::uint64_t{var} << 32).second) return {};
    if (m_.builtin.count(var) != 0) return {};  // gl_FragCoord, gl_VertexID & co. are preloaded
    if (stage_ == Stage::Vertex)                // LD_ATTR in each of the two shaders that reads it
      return PipeCounts{.loadStore = static_cast<double>(positionAttributes_.count(var) +
                                                         varyingAttributes_.count(var))};
    const Type* pt = type(m_.typeOf.count(var) ? m_.typeOf.at(var) : 0);
    const double n = pt != nullptr ? comps(pt->elem) : comps(in.type);
    const bool half = relaxed(var) || relaxed(in.id);
    return PipeCounts{.varying = half ? n : 2 * n};  // 16-bit channels interpolated
  }
  if (sclass == spv::StorageClassUniform || sclass == spv::StorageClassUniformConstant) {
    sc.uniformLoads++;
    return PipeCounts{.loadStore = unpushedShare_};
  }
  return {};
}

PipeCounts InstructionCosts::store(const Insn& in) {
  PipeCounts c = conversions(in);
  if (storageOf(in.operand(1)) == spv::StorageClassOutput && stage_ == Stage::Vertex) {
    // A STORE per output; the first of each shader computes the buffer address first.
    const std::uint64_t shaderKey = storesPosition(in) ? 1 : 2;
    c.loadStore += charged_.insert(shaderKey << 62).second ? 2 : 1;
  }
  return c;
}

PipeCounts InstructionCosts::cost(const Insn& in, StageCost& sc,
                                  const std::function<PipeCounts(std::uint32_t)>& callee) {
  if (in.id != 0 && isConstant(in.id)) return {};  // folded by the backend
  double n = in.type != 0 ? comps(in.type) : 1;
  if (in.id != 0 && in.type != 0 && isPure(in.op)) {
    auto live = live_.find(in.id);
    if (live == live_.end()) return {};  // never read: dead code to the backend
    n = std::min<double>(n, std::popcount(live->second));
  }
  switch (in.op) {
    case spv::OpImageSampleImplicitLod:
    case spv::OpImageSampleExplicitLod:
    case spv::OpImageSampleDrefImplicitLod:
    case spv::OpImageSampleDrefExplicitLod:
    case spv::OpImageSampleProjImplicitLod:
    case spv::OpImageSampleProjExplicitLod:
    case spv::OpImageSampleProjDrefImplicitLod:
    case spv::OpImageSampleProjDrefExplicitLod:
    case spv::OpImageFetch:
    case spv::OpImageGather:
    case spv::OpImageDrefGather:
      sc.textureSamples++;
      return PipeCounts{.texture = 1};
    case spv::OpLoad:
      return load(in, sc);
    case spv::OpStore:
      return store(in);
    case spv::OpKill:
    case spv::OpTerminateInvocation:
    case spv::OpDemoteToHelperInvocation:
      return cvtOps(1);  // DISCARD
    case spv::OpFunctionCall:
      sc.functionCalls++;
      return callee(in.operand(3));
    case spv::OpExtInst: {
      if (m_.glslExtSets.count(in.operand(3)) == 0) return {};
      PipeCounts c = extInst(in, n);
      if (c.fma + c.cvt + c.sfu > 0) c += constantMoves(in);
      return c += conversions(in);
    }
    default: {
      PipeCounts c = arithmetic(in, n);
      if (c.fma + c.cvt + c.sfu > 0) {
        c += conversions(in);
        c += constantMoves(in);
      }
      return c;
    }
  }
}

}  // namespace jcf::budget::detail
