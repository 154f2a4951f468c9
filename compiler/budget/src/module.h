#pragma once
// A small read-only SPIR-V module parser for the cost model (private).

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace jcf::budget::detail {

struct Insn {
  std::uint32_t op = 0;
  const std::uint32_t* w = nullptr;  // w[0] is the opcode word
  std::uint32_t count = 0;           // words including the opcode word
  std::uint32_t type = 0, id = 0;    // result type / result id (0 when absent)
  std::uint32_t operand(std::uint32_t i) const { return i < count ? w[i] : 0; }
};

enum class TypeKind {
  Other,
  Void,
  Bool,
  Int,
  Float,
  Vector,
  Matrix,
  Array,
  Struct,
  Pointer,
  Image,
  SampledImage,
  Sampler
};

struct Type {
  TypeKind kind = TypeKind::Other;
  std::uint32_t width = 32;            // Int/Float
  std::uint32_t count = 1;             // Vector components, Matrix columns, Array length
  std::uint32_t elem = 0;              // component/column/element/pointee type
  std::uint32_t storage = 0;           // Pointer storage class
  std::uint32_t imageDepth = 0;        // Image: 1 = depth image
  std::vector<std::uint32_t> members;  // Struct
};

struct Block {
  std::uint32_t label = 0;
  std::vector<const Insn*> body;  // every instruction after OpLabel, terminator last
  const Insn* merge = nullptr;    // OpLoopMerge / OpSelectionMerge
};

struct Function {
  std::uint32_t id = 0;
  std::vector<Block> blocks;
};

struct Module {
  std::vector<Insn> insns;
  std::map<std::uint32_t, Type> types;
  std::map<std::uint32_t, std::uint32_t> constants;  // id -> first literal word
  std::map<std::uint32_t, std::uint32_t> typeOf;     // result id -> result type id
  std::map<std::uint32_t, const Insn*> def;          // result id -> defining instruction
  std::map<std::uint32_t, std::string> names;
  std::set<std::uint32_t> relaxed;                 // RelaxedPrecision ids
  std::map<std::uint32_t, std::uint32_t> builtin;  // variable id -> BuiltIn
  std::set<std::uint32_t> blockStructs;            // Block / BufferBlock structs
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> memberOffset, matrixStride;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> memberBuiltin;
  std::map<std::uint32_t, std::uint32_t> arrayStride;
  std::map<std::uint32_t, std::uint32_t> variables;  // global variable id -> storage class
  std::set<std::uint32_t> glslExtSets;               // OpExtInstImport "GLSL.std.450"
  std::map<std::uint32_t, Function> functions;
  std::uint32_t entry = 0;
  std::set<std::uint32_t> usedIds;  // ids appearing as operands inside functions
};

// Returns an error message, empty on success.
std::string parse(const std::vector<std::uint32_t>& words, Module& m);

// Scalar components of a value of |type| (vector n, matrix cols*rows, else 1).
std::uint32_t components(const Module& m, std::uint32_t type);

}  // namespace jcf::budget::detail
