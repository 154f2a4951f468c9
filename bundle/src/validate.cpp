// validateBundle: cross-references and value shapes. Messages name the element by index and name.
#include "jcf/bundle/validate.h"

#include <cstdint>
#include <set>
#include <string>

#include "jcf/bundle/format.h"

namespace jcf::bundle {
namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

std::uint64_t components(ValueType t) {
  switch (t) {
    case ValueType::Float:
    case ValueType::Int:
      return 1;
    case ValueType::Vec2:
      return 2;
    case ValueType::Vec3:
      return 3;
    case ValueType::Vec4:
      return 4;
    case ValueType::Mat4:
      return 16;
  }
  return 0;
}

template <class E>
bool inRange(E e, std::uint32_t lo, std::uint32_t hi) {
  auto v = static_cast<std::uint32_t>(e);
  return v >= lo && v <= hi;
}

}  // namespace

std::string validateBundle(const Bundle& b) {
  if (b.sourceName.find_first_of("/\\") != std::string::npos) {
    return "sourceName " + q(b.sourceName) + " must be a file name without directories";
  }

  std::set<std::uint32_t> slots;
  for (std::size_t i = 0; i < b.lights.size(); ++i) {
    const RuntimeLight& l = b.lights[i];
    std::string where = "light " + std::to_string(i);
    if (!inRange(l.kind, 0, 1)) return where + ": bad LightKind";
    if (!slots.insert(l.slot).second) {
      return where + ": slot " + std::to_string(l.slot) + " is used by an earlier light";
    }
  }

  std::set<std::string> targets;
  for (std::size_t i = 0; i < b.targets.size(); ++i) {
    const Target& t = b.targets[i];
    std::string where = "target " + std::to_string(i) + " " + q(t.name);
    if (t.name.empty()) return where + ": empty name";
    if (t.name == format::kOutputTarget) return where + ": 'output' is reserved";
    if (!targets.insert(t.name).second) return where + ": duplicate target name";
    if (!inRange(t.format, 1, 4)) return where + ": bad TargetFormat";
    if (t.sizeDivisor == 0) return where + ": sizeDivisor must be at least 1";
    if (t.fixedSize > 16384) return where + ": fixedSize over 16384";
  }

  std::set<std::string> programs;
  for (std::size_t i = 0; i < b.programs.size(); ++i) {
    const Program& p = b.programs[i];
    std::string where = "program " + std::to_string(i) + " " + q(p.name);
    if (p.name.empty()) return where + ": empty name";
    if (!programs.insert(p.name).second) return where + ": duplicate program name";
    for (std::size_t k = 0; k < p.values.size(); ++k) {
      const UniformValue& v = p.values[k];
      std::string vw = where + " value " + std::to_string(k) + " " + q(v.name);
      if (!inRange(v.type, 1, 6)) return vw + ": bad ValueType";
      if (v.arraySize == 0) return vw + ": arraySize must be at least 1";
      std::uint64_t expected = std::uint64_t{v.arraySize} * components(v.type);
      if (v.data.size() != expected) {
        return vw + ": has " + std::to_string(v.data.size()) + " floats, arraySize " +
               std::to_string(v.arraySize) + " of its type needs " + std::to_string(expected);
      }
    }
  }

  auto findProgram = [&](const std::string& name) -> const Program* {
    for (const Program& p : b.programs) {
      if (p.name == name) return &p;
    }
    return nullptr;
  };
  auto isTargetOrOutput = [&](const std::string& name) {
    return name == format::kOutputTarget || targets.count(name) != 0;
  };

  for (std::size_t i = 0; i < b.passes.size(); ++i) {
    const Pass& p = b.passes[i];
    std::string where = "pass " + std::to_string(i) + " " + q(p.name);
    if (p.name.empty()) return where + ": empty name";
    if (!inRange(p.kind, 1, 4)) return where + ": bad PassKind";
    if (!inRange(p.cull, 0, 2)) return where + ": bad CullMode";
    const Program* program = findProgram(p.program);
    if (program == nullptr) return where + " names unknown program " + q(p.program);
    for (const std::string& t : p.colorTargets) {
      if (!isTargetOrOutput(t)) return where + " names unknown color target " + q(t);
    }
    if (!p.depthTarget.empty() && !isTargetOrOutput(p.depthTarget)) {
      return where + " names unknown depth target " + q(p.depthTarget);
    }
    for (const PassInput& in : p.inputs) {
      if (targets.count(in.target) == 0) {
        return where + " reads unknown target " + q(in.target) +
               (in.target == format::kOutputTarget ? " (the output cannot be sampled)" : "");
      }
      bool found = false;
      for (const SamplerBinding& s : program->samplers) found = found || s.name == in.sampler;
      if (!found) {
        return where + " binds " + q(in.target) + " to sampler " + q(in.sampler) +
               ", which program " + q(p.program) + " does not have";
      }
    }
    if (p.lightSlot < -1) return where + ": lightSlot " + std::to_string(p.lightSlot) + " < -1";
    if (p.kind == PassKind::Shadow) {
      bool found = false;
      for (const RuntimeLight& l : b.lights) {
        found = found || (p.lightSlot >= 0 && l.slot == static_cast<std::uint32_t>(p.lightSlot) &&
                          l.castsShadow);
      }
      if (!found) {
        return where + ": shadow pass for light slot " + std::to_string(p.lightSlot) +
               ", which no shadow-casting light has";
      }
    }
  }

  std::uint64_t noiseBytes = std::uint64_t{b.noiseSize} * b.noiseSize * 4u;
  if (b.noiseTexture.size() != noiseBytes) {
    return "noise texture has " + std::to_string(b.noiseTexture.size()) + " bytes, noiseSize " +
           std::to_string(b.noiseSize) + " needs " + std::to_string(noiseBytes) + " (RGBA8)";
  }
  return {};
}

}  // namespace jcf::bundle
