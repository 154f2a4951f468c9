// validateBundle: enum values (generically, from the field lists), then cross-references and
// value shapes. Messages name the element by index and name.
#include "jcf/bundle/validate.h"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "jcf/bundle/fields.h"

namespace jcf::bundle {
namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }
std::string n(std::uint64_t v) { return std::to_string(v); }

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

// Finds the first enum field holding a value its EnumTraits do not list; the path is the
// firstDifference spelling, e.g. "passes[2].kind".
class EnumCheck {
 public:
  std::string error;

  template <class Fields>
  void section(const format::Tag&, Fields&& fields) {
    fields(*this);
  }

  template <class T>
  void operator()(std::string_view name, const T& value) {
    if (!error.empty()) return;
    const std::string saved = path_;
    path_ = path_.empty() ? std::string(name) : path_ + "." + std::string(name);
    check(value);
    path_ = saved;
  }

 private:
  template <class T>
  void check(const T& v) {
    if constexpr (BundleEnum<T>) {
      if (!isValid(v)) {
        error = path_ + ": " + std::string(EnumTraits<T>::name) + " value " +
                n(static_cast<std::uint32_t>(v)) + " is not one of " + validValues<T>();
      }
    } else if constexpr (Record<T>) {
      visitFields(*this, v);
    } else if constexpr (Vector<T> || FixedArray<T>) {
      // Only containers of records or enums can hold an enum; skip floats and bytes.
      using E = typename T::value_type;
      if constexpr (Record<E> || BundleEnum<E>) {
        const std::string base = path_;
        for (std::size_t i = 0; i < v.size() && error.empty(); ++i) {
          path_ = base + "[" + n(i) + "]";
          check(v[i]);
        }
        path_ = base;
      }
    }
  }

  std::string path_;
};

const RuntimeLight* lightInSlot(const Bundle& b, std::int64_t slot) {
  for (const RuntimeLight& l : b.lights) {
    if (slot >= 0 && l.slot == slot) return &l;
  }
  return nullptr;
}

// The runtime grows its framing by hullReach: a negative or non-finite one would frame nothing.
std::string validateCamera(const Bundle& b) {
  const float reach = b.camera.hullReach;
  if (!std::isfinite(reach) || reach < 0.0f) {
    return "camera.hullReach " + std::to_string(reach) + " must be finite and at least 0";
  }
  return {};
}

std::string validateLights(const Bundle& b) {
  std::set<std::uint32_t> slots;
  for (std::size_t i = 0; i < b.lights.size(); ++i) {
    if (!slots.insert(b.lights[i].slot).second) {
      return "light " + n(i) + ": slot " + n(b.lights[i].slot) + " is used by an earlier light";
    }
  }
  return {};
}

std::string validateTargets(const Bundle& b) {
  std::set<std::string> names;
  std::size_t outputs = 0;
  for (std::size_t i = 0; i < b.targets.size(); ++i) {
    const Target& t = b.targets[i];
    const std::string where = "target " + n(i) + " " + q(t.name);
    if (t.name.empty()) return where + ": empty name";
    if (!names.insert(t.name).second) return where + ": duplicate target name";
    if (t.sizeDivisor == 0) return where + ": sizeDivisor must be at least 1";
    if (t.fixedSize > 16384) return where + ": fixedSize over 16384";
    if (t.samples == 0 || t.samples > 16) return where + ": samples must be 1..16";
    if (t.samples > 1 && t.role != TargetRole::Rendered)
      return where + ": only rendered targets can be multisampled";
    if (t.role == TargetRole::Output) {
      ++outputs;
      if (outputs > 1) return where + ": a second target with role output (one is allowed)";
      if (t.format != TargetFormat::Rgba8 || t.sizeDivisor != 1 || t.fixedSize != 0) {
        return where + ": the output must be rgba8 at sizeDivisor 1 and fixedSize 0";
      }
    }
    if (t.role == TargetRole::NoiseData) {
      if (t.format != TargetFormat::Rgba8 || t.fixedSize != b.noiseSize) {
        return where + ": a noise target must be rgba8 with fixedSize " + n(b.noiseSize) +
               " (noiseSize), not " + std::string(spelling(t.format)) + " with fixedSize " +
               n(t.fixedSize);
      }
    }
  }
  if (outputs == 0) return "no target has role output (exactly one must)";
  const std::uint64_t noiseBytes = std::uint64_t{b.noiseSize} * b.noiseSize * 4u;
  if (b.noiseTexture.size() != noiseBytes) {
    return "noise texture has " + n(b.noiseTexture.size()) + " bytes, noiseSize " + n(b.noiseSize) +
           " needs " + n(noiseBytes) + " (RGBA8)";
  }
  return {};
}

// The target index or light slot a uniform's meaning names.
std::string validateArgument(const Bundle& b, const UniformSlot& u, const std::string& where) {
  switch (u.meaning) {
    case UniformMeaning::TexelSize:
      if (u.argument >= b.targets.size()) {
        return where + ": texel-size of target " + n(u.argument) + ", the bundle has " +
               n(b.targets.size());
      }
      return {};
    case UniformMeaning::LightPosition:
    case UniformMeaning::LightColor: {
      const RuntimeLight* l = lightInSlot(b, u.argument);
      if (l == nullptr || !l->movable) {
        return where + ": " + std::string(spelling(u.meaning)) + " of light slot " + n(u.argument) +
               ", which no movable light has";
      }
      return {};
    }
    case UniformMeaning::ShadowMatrix: {
      const RuntimeLight* l = lightInSlot(b, u.argument);
      if (l == nullptr || !l->castsShadow) {
        return where + ": shadow-matrix of light slot " + n(u.argument) +
               ", which no shadow-casting light has";
      }
      return {};
    }
    default:
      if (u.argument != 0) {
        return where + ": " + std::string(spelling(u.meaning)) + " takes no argument, has " +
               n(u.argument);
      }
      return {};
  }
}

std::string validatePrograms(const Bundle& b) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < b.programs.size(); ++i) {
    const Program& p = b.programs[i];
    const std::string where = "program " + n(i) + " " + q(p.name);
    if (p.name.empty()) return where + ": empty name";
    if (!names.insert(p.name).second) return where + ": duplicate program name";
    for (const auto& [stage, source] :
         {std::pair{"vertex", &p.vertexSource}, std::pair{"fragment", &p.fragmentSource}}) {
      if (source->size() > kMaxStageSourceBytes)
        return where + ": " + stage + " source is " + n(source->size()) + " bytes, more than the " +
               n(kMaxStageSourceBytes) + " a stage may have";
    }
    for (std::size_t k = 0; k < p.uniforms.size(); ++k) {
      const std::string uw = where + " uniform " + n(k) + " " + q(p.uniforms[k].name);
      if (std::string e = validateArgument(b, p.uniforms[k], uw); !e.empty()) return e;
    }
    for (std::size_t k = 0; k < p.values.size(); ++k) {
      const UniformValue& v = p.values[k];
      const std::string vw = where + " value " + n(k) + " " + q(v.name);
      if (v.arraySize == 0) return vw + ": arraySize must be at least 1";
      const std::uint64_t expected = std::uint64_t{v.arraySize} * components(v.type);
      if (v.data.size() != expected) {
        return vw + ": has " + n(v.data.size()) + " floats, arraySize " + n(v.arraySize) +
               " of its type needs " + n(expected);
      }
    }
  }
  return {};
}

// A Resolve pass draws nothing: no program, attachments or inputs, only its resolves.
std::string validateResolvePass(const Bundle& b, const Pass& p, const std::string& where) {
  if (p.program != kNoIndex)
    return where + ": a resolve pass runs no program (" + n(kNoIndex) + ")";
  if (!p.colorTargets.empty() || p.depthTarget != kNoIndex || !p.inputs.empty())
    return where + ": a resolve pass has no attachments or inputs, only resolves";
  if (p.resolves.empty()) return where + ": a resolve pass with nothing to resolve";
  for (std::size_t k = 0; k < p.resolves.size(); ++k) {
    const Resolve& r = p.resolves[k];
    if (r.source >= b.targets.size() || r.destination >= b.targets.size())
      return where + ": resolve " + n(k) + " names target " + n(std::max(r.source, r.destination)) +
             ", the bundle has " + n(b.targets.size());
  }
  return {};
}

std::string validatePass(const Bundle& b, std::size_t i) {
  const Pass& p = b.passes[i];
  const std::string where = "pass " + n(i) + " " + q(p.name);
  if (p.kind == PassKind::Resolve) return validateResolvePass(b, p, where);
  if (!p.resolves.empty()) return where + ": only a resolve pass has resolves";
  if (p.program >= b.programs.size()) {
    return where + ": names program " + n(p.program) + ", the bundle has " + n(b.programs.size());
  }
  const Program& program = b.programs[p.program];
  for (std::size_t k = 0; k < p.colorTargets.size(); ++k) {
    if (p.colorTargets[k].target >= b.targets.size()) {
      return where + ": colour attachment " + n(k) + " names target " +
             n(p.colorTargets[k].target) + ", the bundle has " + n(b.targets.size());
    }
  }
  if (p.depthTarget != kNoIndex && p.depthTarget >= b.targets.size()) {
    return where + ": depth target " + n(p.depthTarget) + ", the bundle has " +
           n(b.targets.size()) + " (" + n(kNoIndex) + " for none)";
  }
  for (std::size_t k = 0; k < p.inputs.size(); ++k) {
    const PassInput& in = p.inputs[k];
    if (in.sampler >= program.samplers.size()) {
      return where + ": input " + n(k) + " names sampler " + n(in.sampler) + ", program " +
             q(program.name) + " has " + n(program.samplers.size());
    }
    if (in.target >= b.targets.size()) {
      return where + ": input " + n(k) + " names target " + n(in.target) + ", the bundle has " +
             n(b.targets.size());
    }
  }
  if (p.lightSlot < -1) return where + ": lightSlot " + std::to_string(p.lightSlot) + " < -1";
  if (p.kind == PassKind::Shadow) {
    const RuntimeLight* l = lightInSlot(b, p.lightSlot);
    if (l == nullptr || !l->castsShadow) {
      return where + ": shadow pass for light slot " + std::to_string(p.lightSlot) +
             ", which no shadow-casting light has";
    }
  }
  return {};
}

std::string validatePasses(const Bundle& b) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < b.passes.size(); ++i) {
    const std::string& name = b.passes[i].name;
    if (name.empty()) return "pass " + n(i) + " '': empty name";
    if (!names.insert(name).second) return "pass " + n(i) + " " + q(name) + ": duplicate pass name";
    if (std::string e = validatePass(b, i); !e.empty()) return e;
  }
  return {};
}

// The render passes cover the passes in order, each exactly once, and invalidate targets that
// exist (what may be invalidated where is checkExecutable's proof).
std::string validateRenderPasses(const Bundle& b) {
  std::uint64_t next = 0;
  for (std::size_t i = 0; i < b.renderPasses.size(); ++i) {
    const RenderPass& r = b.renderPasses[i];
    const std::string where = "render pass " + n(i);
    if (r.passCount == 0) return where + ": holds no pass";
    if (r.firstPass != next)
      return where + ": starts at pass " + n(r.firstPass) + ", the previous one ended before " +
             n(next);
    next = std::uint64_t{r.firstPass} + r.passCount;
    if (next > b.passes.size())
      return where + ": runs to pass " + n(next - 1) + ", the bundle has " + n(b.passes.size());
    for (std::uint32_t t : r.invalidate)
      if (t >= b.targets.size())
        return where + ": invalidates target " + n(t) + ", the bundle has " + n(b.targets.size());
  }
  if (next != b.passes.size())
    return "the render passes end before pass " + n(next) + ": every pass needs one";
  return {};
}

}  // namespace

std::string validateBundle(const Bundle& b) {
  if (b.sourceName.find_first_of("/\\") != std::string::npos) {
    return "sourceName " + q(b.sourceName) + " must be a file name without directories";
  }
  EnumCheck enums;
  visitSections(enums, b);
  if (!enums.error.empty()) return enums.error;
  for (auto check : {validateCamera, validateLights, validateTargets, validatePrograms,
                     validatePasses, validateRenderPasses}) {
    if (std::string e = check(b); !e.empty()) return e;
  }
  return {};
}

}  // namespace jcf::bundle
