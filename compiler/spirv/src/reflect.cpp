#include "jcf/spirv/reflect.hpp"

#include <algorithm>
#include <exception>
#include <spirv_cross/spirv_cross.hpp>
#include <string>

#include "spirv_header.hpp"
#include "spirv_module.hpp"

namespace jcf::spirv {
namespace {

using spirv_cross::SPIRType;

std::string scalarPrefix(SPIRType::BaseType base) {
  switch (base) {
    case SPIRType::Int:
      return "i";
    case SPIRType::UInt:
      return "u";
    case SPIRType::Boolean:
      return "b";
    default:
      return "";
  }
}

std::string scalarName(SPIRType::BaseType base) {
  switch (base) {
    case SPIRType::Int:
      return "int";
    case SPIRType::UInt:
      return "uint";
    case SPIRType::Boolean:
      return "bool";
    case SPIRType::Float:
      return "float";
    default:
      return "unknown";
  }
}

std::string samplerName(const spirv_cross::Compiler& c, const SPIRType& type) {
  const std::string prefix = scalarPrefix(c.get_type(type.image.type).basetype);
  std::string dim;
  switch (type.image.dim) {
    case spv::Dim2D:
      dim = "2D";
      break;
    case spv::Dim3D:
      dim = "3D";
      break;
    case spv::DimCube:
      dim = "Cube";
      break;
    default:
      dim = "Unknown";
      break;
  }
  std::string name = "sampler" + dim;
  if (type.image.arrayed) name += "Array";
  if (type.image.depth) name += "Shadow";
  return prefix + name;
}

std::string typeName(const spirv_cross::Compiler& c, const SPIRType& type) {
  if (type.basetype == SPIRType::SampledImage || type.basetype == SPIRType::Image) {
    return samplerName(c, type);
  }
  if (type.basetype == SPIRType::Struct) return c.get_name(type.self);
  if (type.columns > 1) {
    std::string m = "mat" + std::to_string(type.columns);
    if (type.vecsize != type.columns) m += "x" + std::to_string(type.vecsize);
    return m;
  }
  if (type.vecsize > 1) return scalarPrefix(type.basetype) + "vec" + std::to_string(type.vecsize);
  return scalarName(type.basetype);
}

uint32_t arraySizeOf(const SPIRType& type) { return type.array.empty() ? 0u : type.array.front(); }

template <typename T>
void sortByLocation(std::vector<T>& v) {
  std::sort(v.begin(), v.end(), [](const T& a, const T& b) {
    return a.location != b.location ? a.location < b.location : a.name < b.name;
  });
}

InterfaceVariable interfaceVariable(const spirv_cross::Compiler& c,
                                    const spirv_cross::Resource& r) {
  InterfaceVariable v;
  v.name = r.name;
  const SPIRType& type = c.get_type(r.type_id);
  v.type = typeName(c, type);
  v.arraySize = arraySizeOf(type);
  v.hasLocation = c.has_decoration(r.id, spv::DecorationLocation);
  v.location = v.hasLocation ? c.get_decoration(r.id, spv::DecorationLocation) : 0u;
  v.relaxedPrecision = c.has_decoration(r.id, spv::DecorationRelaxedPrecision);
  v.flat = c.has_decoration(r.id, spv::DecorationFlat);
  v.locationCount = std::max<uint32_t>(1u, type.columns) * std::max<uint32_t>(1u, v.arraySize);
  return v;
}

}  // namespace

Result<Reflection> reflect(const Words& words) {
  Result<Reflection> result;
  if (!detail::checkModuleHeader(words, "reflect", result.diagnostics)) return result;
  Reflection& out = result.value;

  // Default-block uniforms: OpVariable UniformConstant (SPIRV-Cross's
  // ShaderResources has no list for them in this version).
  std::vector<uint32_t> uniformConstantVars;
  bool isVertex = false;
  bool isFragment = false;
  detail::forEachInstruction(words, [&](const detail::Instruction& inst) {
    constexpr uint32_t kOpVariable = 59;
    constexpr uint32_t kStorageUniformConstant = 0;
    if (inst.opcode == kOpVariable && inst.operands.size() >= 3 &&
        inst.operands[2] == kStorageUniformConstant) {
      uniformConstantVars.push_back(inst.operands[1]);
    }
    if (inst.opcode == detail::kOpEntryPoint && !inst.operands.empty()) {
      isVertex |= inst.operands[0] == 0;
      isFragment |= inst.operands[0] == 4;
    }
  });
  if (isVertex == isFragment) {
    result.diagnostics.push_back(
        detail::spirvError("reflect: expected exactly one vertex or fragment entry point"));
    return result;
  }
  out.stage = isVertex ? Stage::Vertex : Stage::Fragment;

  try {
    spirv_cross::Compiler c(words);
    const auto active = c.get_active_interface_variables();
    const spirv_cross::ShaderResources res = c.get_shader_resources(active);
    for (const auto& r : res.stage_inputs) out.inputs.push_back(interfaceVariable(c, r));
    for (const auto& r : res.stage_outputs) out.outputs.push_back(interfaceVariable(c, r));
    sortByLocation(out.inputs);
    sortByLocation(out.outputs);

    for (const auto& r : res.uniform_buffers) {
      UniformBlock b;
      const SPIRType& type = c.get_type(r.base_type_id);
      b.name = c.get_name(r.base_type_id);
      if (b.name.empty()) b.name = r.name;
      b.instanceName = c.get_name(r.id);
      b.size = static_cast<uint32_t>(c.get_declared_struct_size(type));
      b.binding = c.get_decoration(r.id, spv::DecorationBinding);
      for (uint32_t i = 0; i < type.member_types.size(); ++i) {
        BlockMember m;
        const SPIRType& mt = c.get_type(type.member_types[i]);
        m.name = c.get_member_name(r.base_type_id, i);
        m.type = typeName(c, mt);
        m.arraySize = arraySizeOf(mt);
        m.offset = c.type_struct_member_offset(type, i);
        m.size = static_cast<uint32_t>(c.get_declared_struct_member_size(type, i));
        if (!mt.array.empty()) m.arrayStride = c.type_struct_member_array_stride(type, i);
        if (mt.columns > 1) m.matrixStride = c.type_struct_member_matrix_stride(type, i);
        b.members.push_back(std::move(m));
      }
      out.bindByName.push_back(b.name);
      out.uniformBlocks.push_back(std::move(b));
    }
    std::sort(out.uniformBlocks.begin(), out.uniformBlocks.end(),
              [](const UniformBlock& a, const UniformBlock& b) { return a.name < b.name; });

    for (const auto& r : res.sampled_images) {
      Sampler s;
      s.name = r.name;
      const SPIRType& type = c.get_type(r.type_id);
      s.type = typeName(c, type);
      s.arraySize = arraySizeOf(type);
      s.binding = c.get_decoration(r.id, spv::DecorationBinding);
      out.bindByName.push_back(s.name);
      out.samplers.push_back(std::move(s));
    }
    std::sort(out.samplers.begin(), out.samplers.end(), [](const Sampler& a, const Sampler& b) {
      return a.binding != b.binding ? a.binding < b.binding : a.name < b.name;
    });

    for (uint32_t id : uniformConstantVars) {
      if (active.count(id) == 0) continue;
      const SPIRType& type = c.get_type_from_variable(id);
      if (type.basetype == SPIRType::SampledImage || type.basetype == SPIRType::Image ||
          type.basetype == SPIRType::Sampler) {
        continue;
      }
      PlainUniform u;
      u.name = c.get_name(id);
      u.type = typeName(c, type);
      u.arraySize = arraySizeOf(type);
      u.location = c.get_decoration(id, spv::DecorationLocation);
      out.uniforms.push_back(std::move(u));
    }
    std::sort(out.uniforms.begin(), out.uniforms.end(),
              [](const PlainUniform& a, const PlainUniform& b) { return a.name < b.name; });
    std::sort(out.bindByName.begin(), out.bindByName.end());
  } catch (const std::exception& e) {
    result.value = Reflection{};
    result.diagnostics.push_back(
        detail::spirvError(std::string("reflect: SPIRV-Cross: ") + e.what()));
  }
  return result;
}

}  // namespace jcf::spirv
