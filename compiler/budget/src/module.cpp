#include "module.h"

#define SPV_ENABLE_UTILITY_CODE
#include <glslang/SPIRV/spirv.hpp>

namespace jcf::budget::detail {

namespace {

std::string literalString(const Insn& in, std::uint32_t first) {
  std::string s;
  for (std::uint32_t i = first; i < in.count; ++i) {
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((in.w[i] >> (8 * b)) & 0xffu);
      if (c == '\0') return s;
      s.push_back(c);
    }
  }
  return s;
}

}  // namespace

std::uint32_t components(const Module& m, std::uint32_t type) {
  auto it = m.types.find(type);
  if (it == m.types.end()) return 1;
  const Type& t = it->second;
  if (t.kind == TypeKind::Vector) return t.count;
  if (t.kind == TypeKind::Matrix) return t.count * components(m, t.elem);
  return 1;
}

std::string parse(const std::vector<std::uint32_t>& words, Module& m) {
  if (words.size() < 5) return "SPIR-V too short (" + std::to_string(words.size()) + " words)";
  if (words[0] != spv::MagicNumber) return "not SPIR-V (bad magic number)";
  std::size_t at = 5;
  while (at < words.size()) {
    Insn in;
    in.op = words[at] & 0xffffu;
    in.count = words[at] >> 16;
    in.w = &words[at];
    if (in.count == 0 || at + in.count > words.size())
      return "truncated instruction at word " + std::to_string(at);
    bool hasResult = false, hasType = false;
    spv::HasResultAndType(static_cast<spv::Op>(in.op), &hasResult, &hasType);
    if (hasType) in.type = in.operand(1);
    if (hasResult) in.id = in.operand(hasType ? 2 : 1);
    m.insns.push_back(in);
    at += in.count;
  }

  Function* fn = nullptr;
  Block* block = nullptr;
  for (const Insn& in : m.insns) {
    if (in.id != 0) {
      m.def[in.id] = &in;
      if (in.type != 0) m.typeOf[in.id] = in.type;
    }
    const std::uint32_t* w = in.w;
    switch (in.op) {
      case spv::OpEntryPoint:
        if (m.entry == 0) m.entry = in.operand(2);
        break;
      case spv::OpExtInstImport:
        if (literalString(in, 2) == "GLSL.std.450") m.glslExtSets.insert(in.id);
        break;
      case spv::OpName:
        m.names[in.operand(1)] = literalString(in, 2);
        break;
      case spv::OpDecorate: {
        const std::uint32_t target = in.operand(1), dec = in.operand(2);
        if (dec == spv::DecorationRelaxedPrecision) m.relaxed.insert(target);
        if (dec == spv::DecorationBuiltIn) m.builtin[target] = in.operand(3);
        if (dec == spv::DecorationBlock || dec == spv::DecorationBufferBlock)
          m.blockStructs.insert(target);
        if (dec == spv::DecorationArrayStride) m.arrayStride[target] = in.operand(3);
        break;
      }
      case spv::OpMemberDecorate: {
        const auto key = std::make_pair(in.operand(1), in.operand(2));
        const std::uint32_t dec = in.operand(3);
        if (dec == spv::DecorationOffset) m.memberOffset[key] = in.operand(4);
        if (dec == spv::DecorationMatrixStride) m.matrixStride[key] = in.operand(4);
        if (dec == spv::DecorationBuiltIn) m.memberBuiltin[key] = in.operand(4);
        break;
      }
      case spv::OpTypeVoid:
        m.types[w[1]].kind = TypeKind::Void;
        break;
      case spv::OpTypeBool:
        m.types[w[1]].kind = TypeKind::Bool;
        break;
      case spv::OpTypeInt:
      case spv::OpTypeFloat: {
        Type& t = m.types[w[1]];
        t.kind = in.op == spv::OpTypeInt ? TypeKind::Int : TypeKind::Float;
        t.width = in.operand(2);
        break;
      }
      case spv::OpTypeVector:
      case spv::OpTypeMatrix: {
        Type& t = m.types[w[1]];
        t.kind = in.op == spv::OpTypeVector ? TypeKind::Vector : TypeKind::Matrix;
        t.elem = in.operand(2);
        t.count = in.operand(3);
        break;
      }
      case spv::OpTypeArray: {
        Type& t = m.types[w[1]];
        t.kind = TypeKind::Array;
        t.elem = in.operand(2);
        auto c = m.constants.find(in.operand(3));
        t.count = c == m.constants.end() ? 1 : c->second;
        break;
      }
      case spv::OpTypeRuntimeArray: {
        Type& t = m.types[w[1]];
        t.kind = TypeKind::Array;
        t.elem = in.operand(2);
        t.count = 1;
        break;
      }
      case spv::OpTypeStruct: {
        Type& t = m.types[w[1]];
        t.kind = TypeKind::Struct;
        t.members.assign(w + 2, w + in.count);
        break;
      }
      case spv::OpTypePointer: {
        Type& t = m.types[w[1]];
        t.kind = TypeKind::Pointer;
        t.storage = in.operand(2);
        t.elem = in.operand(3);
        break;
      }
      case spv::OpTypeImage: {
        Type& t = m.types[w[1]];
        t.kind = TypeKind::Image;
        t.imageDepth = in.operand(4);
        break;
      }
      case spv::OpTypeSampledImage: {
        Type& t = m.types[w[1]];
        t.kind = TypeKind::SampledImage;
        t.elem = in.operand(2);
        break;
      }
      case spv::OpTypeSampler:
        m.types[w[1]].kind = TypeKind::Sampler;
        break;
      case spv::OpConstant:
      case spv::OpSpecConstant:
        m.constants[in.id] = in.operand(3);
        break;
      case spv::OpVariable:
        if (fn == nullptr) m.variables[in.id] = in.operand(3);
        break;
      case spv::OpFunction:
        fn = &m.functions[in.id];
        fn->id = in.id;
        block = nullptr;
        break;
      case spv::OpFunctionEnd:
        fn = nullptr;
        block = nullptr;
        break;
      case spv::OpLabel:
        if (fn == nullptr) return "OpLabel outside a function";
        fn->blocks.push_back(Block{in.id, {}, nullptr});
        block = &fn->blocks.back();
        break;
      default:
        break;
    }
    if (block != nullptr && in.op != spv::OpLabel) {
      block->body.push_back(&in);
      if (in.op == spv::OpLoopMerge || in.op == spv::OpSelectionMerge) block->merge = &in;
      const std::uint32_t first = (in.type != 0 ? 1u : 0u) + (in.id != 0 ? 1u : 0u) + 1u;
      for (std::uint32_t i = first; i < in.count; ++i) m.usedIds.insert(in.w[i]);
    }
  }
  if (m.entry == 0) return "no OpEntryPoint";
  if (m.functions.find(m.entry) == m.functions.end()) return "entry point function not found";
  return {};
}

}  // namespace jcf::budget::detail
