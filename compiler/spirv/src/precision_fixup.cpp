#include "precision_fixup.hpp"

#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "spirv_module.hpp"

namespace jcf::spirv::detail {
namespace {

// SPIR-V opcodes (see the SPIR-V spec, section 3.49).
enum Op : uint32_t {
  Undef = 1,
  ExtInstImport = 11,
  ExtInst = 12,
  TypeFloat = 22,
  TypeVector = 23,
  TypeImage = 25,
  TypeSampledImage = 27,
  ConstantTrue = 41,
  ConstantFalse = 42,
  Constant = 43,
  ConstantComposite = 44,
  ConstantNull = 46,
  Function = 54,
  Load = 61,
  Decorate = 71,
  MemberDecorate = 72,
  DecorationGroup = 73,
  GroupDecorate = 74,
  GroupMemberDecorate = 75,
  ImageSampleImplicitLod = 87,
  ImageSampleExplicitLod = 88,
  ImageSampleProjImplicitLod = 91,
  ImageSampleProjExplicitLod = 92,
  VectorShuffle = 79,
  CompositeConstruct = 80,
  CompositeExtract = 81,
  CopyObject = 83,
  FNegate = 127,
  FAdd = 129,
  FSub = 131,
  FMul = 133,
  FDiv = 136,
  FRem = 140,
  FMod = 141,
  VectorTimesScalar = 142,
  MatrixTimesScalar = 143,
  VectorTimesMatrix = 144,
  MatrixTimesVector = 145,
  MatrixTimesMatrix = 146,
  Dot = 148,
  Select = 169,
  Phi = 245,
  DecorateId = 332,
};

// Value operands (ids) of |inst| that decide its precision, or false when
// the opcode is not one we restore.
bool valueOperands(const Instruction& inst, uint32_t glslStd, std::vector<uint32_t>& ids) {
  const auto& o = inst.operands;
  ids.clear();
  if (o.size() < 3) return false;
  switch (inst.opcode) {
    case CompositeConstruct:
    case CopyObject:
      ids.assign(o.begin() + 2, o.end());
      return true;
    case CompositeExtract:
    case Load:
    case ImageSampleImplicitLod:
    case ImageSampleExplicitLod:
    case ImageSampleProjImplicitLod:
    case ImageSampleProjExplicitLod:
      ids.push_back(o[2]);  // composite / pointer / sampled image
      return true;
    case VectorShuffle:
      if (o.size() < 4) return false;
      ids.push_back(o[2]);
      ids.push_back(o[3]);
      return true;
    case Select:
      if (o.size() < 5) return false;
      ids.push_back(o[3]);
      ids.push_back(o[4]);
      return true;
    case Phi:
      for (size_t i = 2; i < o.size(); i += 2) ids.push_back(o[i]);
      return true;
    case ExtInst:
      // Arithmetic is deliberately not restored: after mem2reg a highp op
      // fed by mediump values is indistinguishable from a mediump op whose
      // decoration was dropped (`highp float h = m; h * h`), and guessing
      // wrong would put highp work at mediump. Measured, see README.
      (void)glslStd;
      return false;
    default:
      return false;
  }
}

// Ops that only move values (select a component, build a vector, forward).
// Relaxing one of them when all its inputs are already relaxed loses nothing,
// so glslang's highp choice on such an op (e.g. the component extracts of a
// highp constructor `vec4(mediumpVec3, h)`) is no evidence for rule (c).
bool isDataMovement(uint32_t opcode) {
  switch (opcode) {
    case CompositeExtract:
    case CompositeConstruct:
    case VectorShuffle:
    case CopyObject:
    case Load:
    case Phi:
    case Select:
      return true;
    default:
      return false;
  }
}

using Key = std::tuple<uint32_t, uint32_t, uint32_t>;  // opcode, ext inst, result type

Key keyOf(const Instruction& inst) {
  const uint32_t ext = inst.opcode == ExtInst ? inst.operands[3] : 0u;
  return {inst.opcode, ext, inst.operands[0]};
}

struct Scan {
  std::unordered_set<uint32_t> relaxed;
  std::unordered_set<uint32_t> constants;
  std::unordered_set<uint32_t> precisionTypes;
  uint32_t glslStd = 0;
  size_t annotationEnd = 0;  // word offset after the last annotation
  size_t firstTypeOffset = 0;
  std::vector<Instruction> body;  // instructions inside functions
  std::vector<uint32_t> ids;      // scratch

  bool scan(const Words& words) {
    bool inFunctions = false;
    const bool ok = forEachInstruction(words, [&](const Instruction& inst) {
      const auto& o = inst.operands;
      switch (inst.opcode) {
        case ExtInstImport:
          if (o.size() >= 2 && inst.stringAt(1) == "GLSL.std.450") glslStd = o[0];
          break;
        case Decorate:
          if (o.size() >= 2 && o[1] == kDecorationRelaxedPrecision) relaxed.insert(o[0]);
          annotationEnd = inst.offset + 1 + o.size();
          break;
        case MemberDecorate:
        case DecorationGroup:
        case GroupDecorate:
        case GroupMemberDecorate:
        case DecorateId:
          annotationEnd = inst.offset + 1 + o.size();
          break;
        case TypeFloat:
          if (o.size() >= 2 && o[1] == 32) precisionTypes.insert(o[0]);
          break;
        case TypeVector:
          if (o.size() >= 2 && precisionTypes.count(o[1]) != 0) precisionTypes.insert(o[0]);
          break;
        case TypeImage:
        case TypeSampledImage:  // a sampler's precision is its result's precision
          if (!o.empty()) precisionTypes.insert(o[0]);
          break;
        case Undef:
        case ConstantTrue:
        case ConstantFalse:
        case Constant:
        case ConstantComposite:
        case ConstantNull:
          if (o.size() >= 2) constants.insert(o[1]);
          break;
        case Function:
          inFunctions = true;
          break;
        default:
          break;
      }
      if (firstTypeOffset == 0 && inst.opcode >= 19 && inst.opcode <= 39) {
        firstTypeOffset = inst.offset;
      }
      if (inFunctions) body.push_back(inst);
    });
    return ok && glslStd != 0;
  }

  bool candidate(const Instruction& inst) const {
    return inst.operands.size() >= 2 && precisionTypes.count(inst.operands[0]) != 0;
  }

  bool operandsRelaxed(const Instruction& inst) {
    if (!valueOperands(inst, glslStd, ids)) return false;
    bool any = false;
    for (uint32_t id : ids) {
      if (constants.count(id) != 0) continue;
      if (relaxed.count(id) == 0) return false;
      any = true;
    }
    return any;
  }

  // (c): arithmetic kinds that are highp despite only mediump operands.
  void collectKeepHighp(uint32_t limit, std::set<Key>& keepHighp) {
    for (const Instruction& inst : body) {
      if (!candidate(inst) || inst.operands[1] >= limit || isDataMovement(inst.opcode)) continue;
      if (relaxed.count(inst.operands[1]) == 0 && operandsRelaxed(inst)) {
        keepHighp.insert(keyOf(inst));
      }
    }
  }
};

// Fma is what the folder makes of FMul + FAdd: evidence on either counts.
bool keptHighp(const std::set<Key>& keepHighp, const Key& key) {
  if (keepHighp.count(key) != 0) return true;
  constexpr uint32_t kGlslFma = 50;
  const auto [opcode, ext, type] = key;
  if (opcode == ExtInst && ext == kGlslFma) {
    return keepHighp.count(Key{FMul, 0u, type}) != 0 || keepHighp.count(Key{FAdd, 0u, type}) != 0;
  }
  return false;
}

}  // namespace

size_t restoreRelaxedPrecision(Words& words, uint32_t firstNewId, const Words* evidence) {
  Scan m;
  if (!m.scan(words) || words.size() < 5) return 0;
  std::set<Key> keepHighp;
  m.collectKeepHighp(firstNewId, keepHighp);
  if (evidence != nullptr) {
    Scan e;
    if (e.scan(*evidence)) e.collectKeepHighp(~0u, keepHighp);
  }
  auto& relaxed = m.relaxed;
  auto& body = m.body;
  const size_t annotationEnd = m.annotationEnd;
  const size_t firstTypeOffset = m.firstTypeOffset;
  auto candidate = [&](const Instruction& inst) { return m.candidate(inst); };
  auto operandsRelaxed = [&](const Instruction& inst) { return m.operandsRelaxed(inst); };

  std::vector<uint32_t> added;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Instruction& inst : body) {
      if (!candidate(inst)) continue;
      const uint32_t id = inst.operands[1];
      if (id < firstNewId || relaxed.count(id) != 0) continue;
      if (keptHighp(keepHighp, keyOf(inst)) || !operandsRelaxed(inst)) continue;
      relaxed.insert(id);
      added.push_back(id);
      changed = true;
    }
  }
  if (added.empty()) return 0;

  std::vector<uint32_t> decorations;
  for (uint32_t id : added) {
    decorations.push_back((3u << 16) | Decorate);
    decorations.push_back(id);
    decorations.push_back(kDecorationRelaxedPrecision);
  }
  const size_t at = annotationEnd != 0 ? annotationEnd : firstTypeOffset;
  if (at == 0) return 0;
  words.insert(words.begin() + static_cast<std::ptrdiff_t>(at), decorations.begin(),
               decorations.end());
  return added.size();
}

}  // namespace jcf::spirv::detail
