#include "jcf/budget/cost.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>

#include "module.h"

#define SPV_ENABLE_UTILITY_CODE
#include <glslang/SPIRV/GLSL.std.450.h>

#include <glslang/SPIRV/spirv.hpp>

namespace jcf::budget {

using detail::Insn;
using detail::Module;
using detail::Type;
using detail::TypeKind;

PipeCounts& PipeCounts::operator+=(const PipeCounts& o) {
  fma += o.fma;
  cvt += o.cvt;
  sfu += o.sfu;
  texture += o.texture;
  loadStore += o.loadStore;
  varying += o.varying;
  return *this;
}

PipeCounts PipeCounts::operator*(double f) const {
  PipeCounts r = *this;
  r.fma *= f;
  r.cvt *= f;
  r.sfu *= f;
  r.texture *= f;
  r.loadStore *= f;
  r.varying *= f;
  return r;
}

namespace {

struct PipeCycles {
  const char* name;
  double value;
};

std::vector<PipeCycles> pipeCycles(const PipeCounts& c, const Throughput& t) {
  return {{"fma", c.fma / t.fma},
          {"cvt", c.cvt / t.cvt},
          {"sfu", c.sfu / t.sfu},
          {"texture", c.texture / t.texture},
          {"load/store", c.loadStore / t.loadStore},
          {"varying", c.varying / t.varying}};
}

}  // namespace

double cycles(const PipeCounts& c, const Throughput& t) {
  double best = 0;
  for (const auto& p : pipeCycles(c, t)) best = std::max(best, p.value);
  return best;
}

std::string boundPipe(const PipeCounts& c, const Throughput& t) {
  const char* name = "none";
  double best = 0;
  for (const auto& p : pipeCycles(c, t))
    if (p.value > best) {
      best = p.value;
      name = p.name;
    }
  return name;
}

namespace {

PipeCounts fmaOps(double n) { return PipeCounts{.fma = n}; }
PipeCounts cvtOps(double n) { return PipeCounts{.cvt = n}; }
PipeCounts sfuFma(double s, double f) { return PipeCounts{.fma = f, .sfu = s}; }

class Analyzer {
 public:
  Analyzer(const Module& m, Stage stage) : m_(m), stage_(stage) {}

  std::uint32_t comps(std::uint32_t type) const { return detail::components(m_, type); }
  std::uint32_t compsOfId(std::uint32_t id) const {
    auto it = m_.typeOf.find(id);
    return it == m_.typeOf.end() ? 1 : comps(it->second);
  }
  const Type* type(std::uint32_t id) const {
    auto it = m_.types.find(id);
    return it == m_.types.end() ? nullptr : &it->second;
  }
  // Storage class of a pointer value (variable or access chain), 0 if unknown.
  std::uint32_t storageOf(std::uint32_t pointerId) const {
    auto t = m_.typeOf.find(pointerId);
    if (t == m_.typeOf.end()) return 0;
    const Type* pt = type(t->second);
    return pt != nullptr && pt->kind == TypeKind::Pointer ? pt->storage : 0;
  }
  std::uint32_t rootVariable(std::uint32_t pointerId) const {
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
  bool isOpaque(std::uint32_t typeId) const {
    const Type* t = type(typeId);
    while (t != nullptr && t->kind == TypeKind::Array) t = type(t->elem);
    return t != nullptr && (t->kind == TypeKind::Image || t->kind == TypeKind::SampledImage ||
                            t->kind == TypeKind::Sampler);
  }

  // Cost of one instruction; |callees| resolves OpFunctionCall.
  PipeCounts cost(const Insn& in, StageCost& sc,
                  const std::function<PipeCounts(std::uint32_t)>& callee) {
    const double n = in.type != 0 ? comps(in.type) : 1;
    switch (in.op) {
      // FMA pipe: float and integer arithmetic, logic, compares, selects.
      case spv::OpFAdd:
      case spv::OpFSub:
      case spv::OpFMul:
      case spv::OpFNegate:
      case spv::OpIAdd:
      case spv::OpISub:
      case spv::OpIMul:
      case spv::OpSNegate:
      case spv::OpFOrdEqual:
      case spv::OpFUnordEqual:
      case spv::OpFOrdNotEqual:
      case spv::OpFUnordNotEqual:
      case spv::OpFOrdLessThan:
      case spv::OpFUnordLessThan:
      case spv::OpFOrdGreaterThan:
      case spv::OpFUnordGreaterThan:
      case spv::OpFOrdLessThanEqual:
      case spv::OpFUnordLessThanEqual:
      case spv::OpFOrdGreaterThanEqual:
      case spv::OpFUnordGreaterThanEqual:
      case spv::OpIEqual:
      case spv::OpINotEqual:
      case spv::OpSLessThan:
      case spv::OpULessThan:
      case spv::OpSGreaterThan:
      case spv::OpUGreaterThan:
      case spv::OpSLessThanEqual:
      case spv::OpULessThanEqual:
      case spv::OpSGreaterThanEqual:
      case spv::OpUGreaterThanEqual:
      case spv::OpLogicalAnd:
      case spv::OpLogicalOr:
      case spv::OpLogicalNot:
      case spv::OpLogicalEqual:
      case spv::OpLogicalNotEqual:
      case spv::OpSelect:
      case spv::OpBitwiseAnd:
      case spv::OpBitwiseOr:
      case spv::OpBitwiseXor:
      case spv::OpNot:
      case spv::OpShiftLeftLogical:
      case spv::OpShiftRightLogical:
      case spv::OpShiftRightArithmetic:
      case spv::OpIsNan:
      case spv::OpIsInf:
      case spv::OpVectorTimesScalar:
      case spv::OpMatrixTimesScalar:
      case spv::OpDPdx:
      case spv::OpDPdy:
      case spv::OpFwidth:
        return fmaOps(n);
      case spv::OpAny:
      case spv::OpAll:
        return fmaOps(compsOfId(in.operand(3)));
      case spv::OpDot:
        return fmaOps(compsOfId(in.operand(3)));  // n: one mul + (n-1) fma
      case spv::OpMatrixTimesVector:              // rows*cols = components of the matrix
        return fmaOps(compsOfId(in.operand(3)));
      case spv::OpVectorTimesMatrix:
        return fmaOps(compsOfId(in.operand(4)));
      case spv::OpMatrixTimesMatrix: {
        // (r x k) * (k x c): r*c results, k fma each.
        const Type* b = type(m_.typeOf.count(in.operand(4)) ? m_.typeOf.at(in.operand(4)) : 0);
        const double k = b != nullptr ? comps(b->elem) : 4;
        return fmaOps(n * k);
      }
      case spv::OpOuterProduct:
        return fmaOps(n);
      case spv::OpFDiv:
        return sfuFma(n, n);  // rcp + mul
      case spv::OpSDiv:
      case spv::OpUDiv:
      case spv::OpSMod:
      case spv::OpUMod:
      case spv::OpSRem:
        return sfuFma(n, 4 * n);  // no integer divider: float rcp + fix-up
      case spv::OpFMod:
      case spv::OpFRem:
        return sfuFma(n, 3 * n);  // x - y * floor(x / y)
      // CVT pipe.
      case spv::OpConvertFToU:
      case spv::OpConvertFToS:
      case spv::OpConvertSToF:
      case spv::OpConvertUToF:
      case spv::OpUConvert:
      case spv::OpSConvert:
      case spv::OpFConvert:
      case spv::OpQuantizeToF16:
      case spv::OpBitcast:
        return cvtOps(n);
      // Texture pipe.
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
      case spv::OpLoad: {
        if (isOpaque(in.type)) return {};
        const std::uint32_t sclass = storageOf(in.operand(3));
        if (sclass == spv::StorageClassInput) {
          sc.varyingLoads++;
          sc.varyingComponents += comps(in.type);
          return PipeCounts{0, 0, 0, 0, 1};
        }
        if (sclass == spv::StorageClassUniform || sclass == spv::StorageClassUniformConstant) {
          sc.uniformLoads++;
          return PipeCounts{0, 0, 0, 0, 1};
        }
        return {};
      }
      case spv::OpFunctionCall:
        sc.functionCalls++;
        return callee(in.operand(3));
      case spv::OpExtInst:
        if (m_.glslExtSets.count(in.operand(3)) != 0) return extInst(in, n);
        return {};
      default:
        return {};
    }
  }

  PipeCounts extInst(const Insn& in, double n) {
    const std::uint32_t arg0 = in.operand(5);
    const double a = compsOfId(arg0);  // components of the first argument
    switch (in.operand(4)) {
      case GLSLstd450Round:
      case GLSLstd450RoundEven:
      case GLSLstd450Trunc:
      case GLSLstd450FAbs:
      case GLSLstd450SAbs:
      case GLSLstd450FSign:
      case GLSLstd450SSign:
      case GLSLstd450Floor:
      case GLSLstd450Ceil:
      case GLSLstd450Fract:
      case GLSLstd450Radians:
      case GLSLstd450Degrees:
      case GLSLstd450FMin:
      case GLSLstd450UMin:
      case GLSLstd450SMin:
      case GLSLstd450FMax:
      case GLSLstd450UMax:
      case GLSLstd450SMax:
      case GLSLstd450NMin:
      case GLSLstd450NMax:
      case GLSLstd450Step:
      case GLSLstd450Fma:
      case GLSLstd450FindILsb:
      case GLSLstd450FindSMsb:
      case GLSLstd450FindUMsb:
        return fmaOps(n);
      case GLSLstd450FClamp:
      case GLSLstd450UClamp:
      case GLSLstd450SClamp:
      case GLSLstd450NClamp:
      case GLSLstd450FMix:
        return fmaOps(2 * n);  // max+min; sub+fma
      case GLSLstd450SmoothStep:
        // t = clamp((x - e0) / (e1 - e0), 0, 1); t * t * (3 - 2 t)
        return sfuFma(n, 8 * n);
      case GLSLstd450Modf:
      case GLSLstd450ModfStruct:
        return fmaOps(2 * a);
      case GLSLstd450Exp2:
      case GLSLstd450Log2:
      case GLSLstd450Sqrt:
      case GLSLstd450InverseSqrt:
      case GLSLstd450Sin:
      case GLSLstd450Cos:
        return sfuFma(n, 0);
      case GLSLstd450Exp:
      case GLSLstd450Log:
        return sfuFma(n, n);  // exp2(x * log2(e)), log2(x) * ln(2)
      case GLSLstd450Pow:
        return sfuFma(2 * n, n);  // exp2(y * log2(x))
      case GLSLstd450Tan:
        return sfuFma(3 * n, n);  // sin, cos, rcp, mul
      case GLSLstd450Asin:
      case GLSLstd450Acos:
      case GLSLstd450Atan:
        return sfuFma(n, 6 * n);  // polynomial + sqrt/rcp
      case GLSLstd450Atan2:
        return sfuFma(n, 8 * n);
      case GLSLstd450Sinh:
      case GLSLstd450Cosh:
      case GLSLstd450Tanh:
      case GLSLstd450Asinh:
      case GLSLstd450Acosh:
      case GLSLstd450Atanh:
        return sfuFma(2 * n, 3 * n);
      case GLSLstd450Length:
        return sfuFma(1, a);  // dot + sqrt
      case GLSLstd450Distance:
        return sfuFma(1, 2 * a);  // sub + dot + sqrt
      case GLSLstd450Normalize:
        return sfuFma(1, 2 * a);  // dot + rsq + mul
      case GLSLstd450Cross:
        return fmaOps(6);
      case GLSLstd450FaceForward:
        return fmaOps(2 * a + 1);  // dot + compare + select(negate)
      case GLSLstd450Reflect:
        return fmaOps(2 * a + 1);  // dot, 2*d, fma per component
      case GLSLstd450Refract:
        return sfuFma(1, 3 * a + 6);  // dot, k = 1 - eta^2 (1 - d^2), sqrt, 2 fma/comp
      case GLSLstd450Determinant:
        return fmaOps(a >= 4 ? 40 : (a >= 3 ? 12 : 3));
      case GLSLstd450MatrixInverse:
        return sfuFma(1, a >= 4 ? 100 : (a >= 3 ? 30 : 6));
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
      case GLSLstd450Ldexp:
        return PipeCounts{.fma = n, .cvt = n};
      default:
        return fmaOps(n);
    }
  }

  const Module& m_;
  Stage stage_;
};

// Combines two counts pipe by pipe (min or max): each pipe's extreme path is its own.
template <typename Pick>
PipeCounts perPipe(const PipeCounts& a, const PipeCounts& b, Pick pick) {
  return PipeCounts{pick(a.fma, b.fma),         pick(a.cvt, b.cvt),
                    pick(a.sfu, b.sfu),         pick(a.texture, b.texture),
                    pick(a.loadStore, b.loadStore), pick(a.varying, b.varying)};
}

bool isArithmetic(const PipeCounts& c) { return c.fma + c.cvt + c.sfu > 0; }

// ES uniform vector rules: scalar/vecN 1, matCxR C, arrays times length, structs summed.
std::uint32_t vectorsOf(const Module& m, std::uint32_t typeId) {
  auto it = m.types.find(typeId);
  if (it == m.types.end()) return 1;
  const Type& t = it->second;
  switch (t.kind) {
    case TypeKind::Matrix:
      return t.count;
    case TypeKind::Array:
      return t.count * vectorsOf(m, t.elem);
    case TypeKind::Struct: {
      std::uint32_t s = 0;
      for (auto mem : t.members) s += vectorsOf(m, mem);
      return s;
    }
    default:
      return 1;
  }
}

std::uint32_t arrayCount(const Module& m, std::uint32_t typeId) {
  auto it = m.types.find(typeId);
  if (it == m.types.end()) return 1;
  if (it->second.kind == TypeKind::Array) return it->second.count * arrayCount(m, it->second.elem);
  return 1;
}

// std140 byte size of a member type, from its decorations where present.
std::uint32_t std140Size(const Module& m, std::uint32_t typeId, std::uint32_t matrixStride) {
  auto it = m.types.find(typeId);
  if (it == m.types.end()) return 4;
  const Type& t = it->second;
  switch (t.kind) {
    case TypeKind::Vector:
      return 4 * t.count;
    case TypeKind::Matrix:
      return (matrixStride ? matrixStride : 16) * t.count;
    case TypeKind::Array: {
      auto s = m.arrayStride.find(typeId);
      const std::uint32_t stride = s != m.arrayStride.end() ? s->second : 16;
      return stride * t.count;
    }
    case TypeKind::Struct: {
      std::uint32_t end = 0;
      for (std::uint32_t i = 0; i < t.members.size(); ++i) {
        auto off = m.memberOffset.find({typeId, i});
        auto ms = m.matrixStride.find({typeId, i});
        const std::uint32_t o = off != m.memberOffset.end() ? off->second : end;
        end = std::max(
            end, o + std140Size(m, t.members[i], ms != m.matrixStride.end() ? ms->second : 0));
      }
      return (end + 15u) / 16u * 16u;
    }
    default:
      return 4;
  }
}

struct BlockInfo {
  PipeCounts cost;
  std::vector<std::size_t> succ;
  double repeat = 1;  // product of the trip counts of the loops around it
  bool exit = false;  // ends in a return / kill
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Constant trip count of the loop whose header is |header| (index into |blocks|), if the
// loop has the shape `for (i = c0; i <op> c1; i += c2)`.
struct Trips {
  double count = 1;
  std::size_t exitTest = 0;  // block whose conditional branch leaves the loop
};

std::optional<Trips> tripCount(const Module& m, const detail::Function& f, std::size_t header,
                               const std::map<std::uint32_t, std::size_t>& index) {
  const detail::Block& h = f.blocks[header];
  const std::uint32_t mergeLabel = h.merge->operand(1);
  // The exit test: the conditional branch in the header or its single successor.
  std::vector<std::size_t> candidates{header};
  const Insn* term = h.body.back();
  if (term->op == spv::OpBranch) {
    auto it = index.find(term->operand(1));
    if (it != index.end()) candidates.push_back(it->second);
  }
  for (std::size_t c : candidates) {
    const Insn* t = f.blocks[c].body.back();
    if (t->op != spv::OpBranchConditional) continue;
    if (t->operand(2) != mergeLabel && t->operand(3) != mergeLabel) continue;
    auto cond = m.def.find(t->operand(1));
    if (cond == m.def.end()) return std::nullopt;
    const Insn& cmp = *cond->second;
    if (cmp.count < 5) return std::nullopt;
    std::uint32_t phiId = cmp.operand(3), limitId = cmp.operand(4);
    bool swapped = false;
    if (m.constants.count(phiId) != 0) {
      std::swap(phiId, limitId);
      swapped = true;
    }
    auto phiDef = m.def.find(phiId);
    if (m.constants.count(limitId) == 0 || phiDef == m.def.end() ||
        phiDef->second->op != spv::OpPhi)
      return std::nullopt;
    const Insn& phi = *phiDef->second;
    std::optional<double> init, step;
    for (std::uint32_t i = 3; i + 1 < phi.count; i += 2) {
      const std::uint32_t v = phi.operand(i);
      if (m.constants.count(v) != 0) {
        init = static_cast<std::int32_t>(m.constants.at(v));
        continue;
      }
      auto d = m.def.find(v);
      if (d == m.def.end()) return std::nullopt;
      const Insn& upd = *d->second;
      if ((upd.op == spv::OpIAdd || upd.op == spv::OpISub) &&
          (upd.operand(3) == phiId || upd.operand(4) == phiId)) {
        const std::uint32_t other = upd.operand(3) == phiId ? upd.operand(4) : upd.operand(3);
        if (m.constants.count(other) == 0) return std::nullopt;
        double s = static_cast<std::int32_t>(m.constants.at(other));
        step = upd.op == spv::OpISub ? -s : s;
      } else {
        return std::nullopt;
      }
    }
    if (!init || !step || *step == 0) return std::nullopt;
    const double limit = static_cast<std::int32_t>(m.constants.at(limitId));
    (void)swapped;
    bool inclusive = cmp.op == spv::OpSLessThanEqual || cmp.op == spv::OpULessThanEqual ||
                     cmp.op == spv::OpSGreaterThanEqual || cmp.op == spv::OpUGreaterThanEqual;
    if (t->operand(2) == mergeLabel) inclusive = !inclusive;  // exit condition: negated test
    const double span = *step > 0 ? limit - *init : *init - limit;
    const double trips =
        inclusive ? std::floor(span / std::abs(*step)) + 1.0 : std::ceil(span / std::abs(*step));
    return Trips{std::max(1.0, trips), c};  // the body runs at least once
  }
  return std::nullopt;
}

}  // namespace

StageCost analyzeStage(const std::vector<std::uint32_t>& words, Stage stage,
                       std::string_view essl) {
  StageCost sc;
  sc.stage = stage;
  sc.spirvBytes = words.size() * sizeof(std::uint32_t);
  sc.esslBytes = essl.size();
  Module m;
  sc.error = detail::parse(words, m);
  if (!sc.error.empty()) {
    sc.longestPath = PipeCounts{};
    return sc;
  }
  Analyzer an(m, stage);

  // Total cost of a function body (used for calls; conservative: every block once).
  std::map<std::uint32_t, PipeCounts> calleeTotals;
  std::function<PipeCounts(std::uint32_t)> calleeCost;
  std::set<std::uint32_t> inProgress;
  StageCost scratch;
  calleeCost = [&](std::uint32_t fid) -> PipeCounts {
    auto done = calleeTotals.find(fid);
    if (done != calleeTotals.end()) return done->second;
    auto f = m.functions.find(fid);
    if (f == m.functions.end() || inProgress.count(fid) != 0) return {};
    inProgress.insert(fid);
    PipeCounts total;
    for (const auto& b : f->second.blocks)
      for (const Insn* in : b.body) total += an.cost(*in, scratch, calleeCost);
    inProgress.erase(fid);
    return calleeTotals[fid] = total;
  };

  const detail::Function& f = m.functions.at(m.entry);
  const std::size_t nb = f.blocks.size();
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < nb; ++i) index[f.blocks[i].label] = i;

  std::vector<BlockInfo> info(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    for (const Insn* in : f.blocks[i].body) {
      const PipeCounts c = an.cost(*in, sc, calleeCost);
      info[i].cost += c;
      if (isArithmetic(c) && m.relaxed.count(in->id) != 0) sc.mediumpOps += c.arithmetic();
      if (in->op == spv::OpBranchConditional || in->op == spv::OpSwitch) sc.branches++;
      if (in->op == spv::OpLoopMerge) sc.loops++;
    }
    const Insn* t = f.blocks[i].body.empty() ? nullptr : f.blocks[i].body.back();
    auto addSucc = [&](std::uint32_t label) {
      auto it = index.find(label);
      if (it == index.end()) return;
      if (it->second > i) {
        info[i].succ.push_back(it->second);
        return;
      }
      // An edge to an earlier block is a loop back edge (blocks are in dominance order):
      // the path continues at the loop's merge block instead.
      const Insn* mg = f.blocks[it->second].merge;
      if (mg != nullptr && mg->op == spv::OpLoopMerge) {
        auto merge = index.find(mg->operand(1));
        if (merge != index.end() && merge->second > i) info[i].succ.push_back(merge->second);
      }
    };
    if (t != nullptr) {
      info[i].exit = t->op == spv::OpReturn || t->op == spv::OpReturnValue ||
                     t->op == spv::OpKill || t->op == spv::OpUnreachable ||
                     t->op == spv::OpTerminateInvocation;
      if (t->op == spv::OpBranch) addSucc(t->operand(1));
      if (t->op == spv::OpBranchConditional) {
        addSucc(t->operand(2));
        addSucc(t->operand(3));
      }
      if (t->op == spv::OpSwitch) {
        addSucc(t->operand(2));
        for (std::uint32_t k = 4; k < t->count; k += 2) addSucc(t->operand(k));
      }
    }
    sc.total += info[i].cost;
  }
  sc.arithmeticOps = sc.total.arithmetic();

  // Loops: blocks of the loop construct (reachable from the header without passing the
  // merge block) repeat trip-count times; unknown trip count -> longest path unbounded.
  for (std::size_t h = 0; h < nb; ++h) {
    const Insn* mg = f.blocks[h].merge;
    if (mg == nullptr || mg->op != spv::OpLoopMerge) continue;
    const auto trips = tripCount(m, f, h, index);
    if (!trips) sc.unboundedLoops++;
    const std::size_t mergeIdx = index.count(mg->operand(1)) ? index.at(mg->operand(1)) : nb;
    if (trips) {
      // A constant trip count >= 1: no path skips the body.
      auto& succ = info[trips->exitTest].succ;
      succ.erase(std::remove(succ.begin(), succ.end(), mergeIdx), succ.end());
    }
    std::vector<bool> seen(nb, false);
    std::vector<std::size_t> stack{h};
    while (!stack.empty()) {
      const std::size_t b = stack.back();
      stack.pop_back();
      if (b == mergeIdx || seen[b]) continue;
      seen[b] = true;
      info[b].repeat *= trips ? trips->count : 1.0;
      for (std::size_t s : info[b].succ) stack.push_back(s);
    }
  }

  // Shortest / longest path over the acyclic CFG, per pipe (forward edges only, so index
  // order is a topological order).
  const double inf = std::numeric_limits<double>::infinity();
  auto pathPerPipe = [&](bool longest) {
    std::vector<PipeCounts> best(nb);
    std::vector<bool> reached(nb, false);
    reached[0] = true;
    best[0] = info[0].cost * info[0].repeat;
    PipeCounts exit;
    bool exitSet = false;
    auto pick = [&](double a, double b) { return longest ? std::max(a, b) : std::min(a, b); };
    for (std::size_t i = 0; i < nb; ++i) {
      if (!reached[i]) continue;
      if (info[i].exit) {
        if (!exitSet) {
          exit = best[i];
          exitSet = true;
        } else {
          exit = perPipe(exit, best[i], pick);
        }
      }
      for (std::size_t s : info[i].succ) {
        PipeCounts cand = best[i];
        cand += info[s].cost * info[s].repeat;
        if (!reached[s]) {
          best[s] = cand;
          reached[s] = true;
        } else {
          best[s] = perPipe(best[s], cand, pick);
        }
      }
    }
    return exit;
  };
  (void)inf;
  sc.shortestPath = pathPerPipe(false);
  if (sc.unboundedLoops == 0) sc.longestPath = pathPerPipe(true);

  // Resources.
  std::set<std::uint32_t> usedVars;
  for (const auto& [fid, fn] : m.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        std::uint32_t ptr = 0;
        if (in->op == spv::OpLoad || in->op == spv::OpAccessChain ||
            in->op == spv::OpInBoundsAccessChain)
          ptr = in->operand(3);
        if (in->op == spv::OpStore) ptr = in->operand(1);
        if (ptr != 0) {
          const std::uint32_t root = an.rootVariable(ptr);
          if (root != 0) usedVars.insert(root);
        }
      }
  for (const auto& [var, sclass] : m.variables) {
    const std::uint32_t ptrType = m.typeOf.count(var) ? m.typeOf.at(var) : 0;
    const Type* pt = an.type(ptrType);
    if (pt == nullptr) continue;
    const std::uint32_t valueType = pt->elem;
    const bool builtin = m.builtin.count(var) != 0 || [&] {
      const Type* st = an.type(valueType);
      return st != nullptr && st->kind == TypeKind::Struct &&
             m.memberBuiltin.count({valueType, 0}) != 0;
    }();
    const bool used = usedVars.count(var) != 0;
    if (sclass == spv::StorageClassUniformConstant && used) {
      if (an.isOpaque(valueType))
        sc.resources.samplers += arrayCount(m, valueType);
      else
        sc.resources.uniformVectors += vectorsOf(m, valueType);
    }
    if (sclass == spv::StorageClassUniform && used) {
      sc.resources.uniformBlocks++;
      std::uint32_t structType = valueType;
      while (an.type(structType) && an.type(structType)->kind == TypeKind::Array)
        structType = an.type(structType)->elem;
      sc.resources.maxUniformBlockSize =
          std::max(sc.resources.maxUniformBlockSize, std140Size(m, structType, 0));
    }
    if (!builtin && used) {
      if ((stage == Stage::Vertex && sclass == spv::StorageClassOutput) ||
          (stage == Stage::Fragment && sclass == spv::StorageClassInput))
        sc.resources.varyingVectors += vectorsOf(m, valueType);
      if (stage == Stage::Fragment && sclass == spv::StorageClassOutput)
        sc.resources.drawBuffers += arrayCount(m, valueType);
    }
  }

  // Precision: backward slice of what is stored to gl_Position / gl_FragDepth.
  auto isRelaxedValue = [&](std::uint32_t id) { return m.relaxed.count(id) != 0; };
  std::vector<std::pair<std::uint32_t, std::string>> roots;
  for (const auto& [fid, fn] : m.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        if (in->op != spv::OpStore) continue;
        const std::uint32_t root = an.rootVariable(in->operand(1));
        std::uint32_t bi = m.builtin.count(root) ? m.builtin.at(root) : ~0u;
        if (bi == ~0u) {
          // gl_PerVertex block: the access chain's first index selects the member.
          auto d = m.def.find(in->operand(1));
          const std::uint32_t vt = an.type(m.typeOf.count(root) ? m.typeOf.at(root) : 0)
                                       ? an.type(m.typeOf.at(root))->elem
                                       : 0;
          if (d != m.def.end() && d->second->op == spv::OpAccessChain && d->second->count > 4 &&
              m.constants.count(d->second->operand(4))) {
            auto mb = m.memberBuiltin.find({vt, m.constants.at(d->second->operand(4))});
            if (mb != m.memberBuiltin.end()) bi = mb->second;
          }
        }
        if (bi == spv::BuiltInPosition) roots.push_back({in->operand(2), "gl_Position"});
        if (bi == spv::BuiltInFragDepth) roots.push_back({in->operand(2), "gl_FragDepth"});
      }
  for (const auto& [value, what] : roots) {
    std::set<std::uint32_t> seen;
    std::vector<std::uint32_t> stack{value};
    std::uint32_t bad = 0;
    while (!stack.empty() && bad == 0) {
      const std::uint32_t id = stack.back();
      stack.pop_back();
      if (!seen.insert(id).second) continue;
      auto d = m.def.find(id);
      if (d == m.def.end()) continue;
      const Insn& in = *d->second;
      if (in.op == spv::OpConstant || in.op == spv::OpConstantComposite ||
          in.op == spv::OpVariable || in.op == spv::OpLabel || in.op == spv::OpFunction)
        continue;
      if (isRelaxedValue(id) && in.type != 0) {
        bad = id;
        break;
      }
      const std::uint32_t first = (in.type != 0 ? 1u : 0u) + (in.id != 0 ? 1u : 0u) + 1u;
      for (std::uint32_t i = first; i < in.count; ++i)
        if (m.def.count(in.w[i]) != 0) stack.push_back(in.w[i]);
    }
    if (bad != 0) {
      const std::string nm = m.names.count(bad) ? " ('" + m.names.at(bad) + "')" : "";
      sc.precisionWarnings.push_back("mediump value %" + std::to_string(bad) + nm + " flows into " +
                                     what);
    }
  }
  // Depth texture samples: a sample from a depth image or a sampler named *depth* must be
  // highp, and so must the arithmetic it feeds directly (up to the first comparison).
  for (const auto& [fid, fn] : m.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        if (in->op < spv::OpImageSampleImplicitLod ||
            in->op > spv::OpImageSampleProjDrefExplicitLod)
          continue;
        std::uint32_t sampledImage = in->operand(3);
        auto d = m.def.find(sampledImage);
        std::uint32_t var = 0;
        if (d != m.def.end() && d->second->op == spv::OpLoad)
          var = an.rootVariable(d->second->operand(3));
        const std::string name = m.names.count(var) ? lower(m.names.at(var)) : "";
        const Type* vt = an.type(m.typeOf.count(var) ? m.typeOf.at(var) : 0);
        const Type* st = vt ? an.type(vt->elem) : nullptr;
        const Type* it = st && st->kind == TypeKind::SampledImage ? an.type(st->elem) : nullptr;
        const bool depth = name.find("depth") != std::string::npos || (it && it->imageDepth == 1);
        if (!depth) continue;
        if (isRelaxedValue(in->id) || isRelaxedValue(var)) {
          sc.precisionWarnings.push_back("mediump sample of depth texture '" +
                                         (m.names.count(var) ? m.names.at(var) : "?") + "'");
        }
      }
  return sc;
}

ProgramCost analyzeProgram(std::string name, const std::vector<std::uint32_t>& vertexWords,
                           const std::vector<std::uint32_t>& fragmentWords,
                           std::string_view vertexEssl, std::string_view fragmentEssl) {
  ProgramCost p;
  p.name = std::move(name);
  p.vertex = analyzeStage(vertexWords, Stage::Vertex, vertexEssl);
  p.fragment = analyzeStage(fragmentWords, Stage::Fragment, fragmentEssl);
  return p;
}

}  // namespace jcf::budget
