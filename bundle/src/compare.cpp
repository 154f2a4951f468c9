// firstDifference: walks both bundles field by field in declaration order.
#include "jcf/bundle/compare.h"

#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace jcf::bundle {
namespace {

std::string show(const std::string& s) { return "'" + s + "'"; }
std::string show(bool v) { return v ? "true" : "false"; }
std::string show(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g (0x%08X)", static_cast<double>(v),
                std::bit_cast<std::uint32_t>(v));
  return buf;
}
template <class T>
std::string show(T v) {
  if constexpr (std::is_enum_v<T>) {
    return std::to_string(static_cast<std::underlying_type_t<T>>(v));
  } else {
    return std::to_string(v);
  }
}

bool same(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}
template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}

class Differ {
 public:
  std::optional<std::string> result;

  template <class T>
  void field(const std::string& path, const T& a, const T& b) {
    if (!result && !same(a, b)) result = path + ": " + show(a) + " vs " + show(b);
  }
  template <class T, std::size_t N>
  void field(const std::string& path, const std::array<T, N>& a, const std::array<T, N>& b) {
    for (std::size_t i = 0; i < N; ++i) field(path + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  // Vectors: sizes first, then each element through `each(path, a, b)`.
  template <class T, class F>
  void list(const std::string& path, const std::vector<T>& a, const std::vector<T>& b, F each) {
    if (result) return;
    if (a.size() != b.size()) {
      result = path + ".size(): " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
      return;
    }
    for (std::size_t i = 0; i < a.size() && !result; ++i) {
      each(path + "[" + std::to_string(i) + "]", a[i], b[i]);
    }
  }
  template <class T>
  void list(const std::string& path, const std::vector<T>& a, const std::vector<T>& b) {
    list(path, a, b, [this](const std::string& p, const T& x, const T& y) { field(p, x, y); });
  }
};

}  // namespace

std::optional<std::string> firstDifference(const Bundle& a, const Bundle& b) {
  Differ d;
  d.field("compilerVersion", a.compilerVersion, b.compilerVersion);
  d.field("sourceHash", a.sourceHash, b.sourceHash);
  d.field("sourceName", a.sourceName, b.sourceName);

  d.field("camera.orthographic", a.camera.orthographic, b.camera.orthographic);
  d.field("camera.background", a.camera.background, b.camera.background);
  d.field("camera.fovDegrees", a.camera.fovDegrees, b.camera.fovDegrees);
  d.field("camera.margin", a.camera.margin, b.camera.margin);
  d.field("camera.direction", a.camera.direction, b.camera.direction);
  d.field("camera.up", a.camera.up, b.camera.up);

  d.list("lights", a.lights, b.lights,
         [&](const std::string& p, const RuntimeLight& x, const RuntimeLight& y) {
           d.field(p + ".slot", x.slot, y.slot);
           d.field(p + ".kind", x.kind, y.kind);
           d.field(p + ".position", x.position, y.position);
           d.field(p + ".color", x.color, y.color);
           d.field(p + ".movable", x.movable, y.movable);
           d.field(p + ".castsShadow", x.castsShadow, y.castsShadow);
           d.field(p + ".shadowStrength", x.shadowStrength, y.shadowStrength);
         });

  d.list("targets", a.targets, b.targets,
         [&](const std::string& p, const Target& x, const Target& y) {
           d.field(p + ".name", x.name, y.name);
           d.field(p + ".format", x.format, y.format);
           d.field(p + ".sizeDivisor", x.sizeDivisor, y.sizeDivisor);
           d.field(p + ".fixedSize", x.fixedSize, y.fixedSize);
         });

  d.list("passes", a.passes, b.passes, [&](const std::string& p, const Pass& x, const Pass& y) {
    d.field(p + ".name", x.name, y.name);
    d.field(p + ".kind", x.kind, y.kind);
    d.field(p + ".program", x.program, y.program);
    d.field(p + ".object", x.object, y.object);
    d.list(p + ".colorTargets", x.colorTargets, y.colorTargets);
    d.field(p + ".depthTarget", x.depthTarget, y.depthTarget);
    d.list(p + ".inputs", x.inputs, y.inputs,
           [&](const std::string& q, const PassInput& u, const PassInput& v) {
             d.field(q + ".sampler", u.sampler, v.sampler);
             d.field(q + ".target", u.target, v.target);
           });
    d.field(p + ".clearColor", x.clearColor, y.clearColor);
    d.field(p + ".clearDepth", x.clearDepth, y.clearDepth);
    d.field(p + ".depthTest", x.depthTest, y.depthTest);
    d.field(p + ".depthWrite", x.depthWrite, y.depthWrite);
    d.field(p + ".cull", x.cull, y.cull);
    d.field(p + ".lightSlot", x.lightSlot, y.lightSlot);
  });

  d.list("programs", a.programs, b.programs,
         [&](const std::string& p, const Program& x, const Program& y) {
           d.field(p + ".name", x.name, y.name);
           d.field(p + ".vertexSource", x.vertexSource, y.vertexSource);
           d.field(p + ".fragmentSource", x.fragmentSource, y.fragmentSource);
           d.list(p + ".attributes", x.attributes, y.attributes,
                  [&](const std::string& q, const Attribute& u, const Attribute& v) {
                    d.field(q + ".name", u.name, v.name);
                    d.field(q + ".location", u.location, v.location);
                    d.field(q + ".type", u.type, v.type);
                  });
           d.list(p + ".samplers", x.samplers, y.samplers,
                  [&](const std::string& q, const SamplerBinding& u, const SamplerBinding& v) {
                    d.field(q + ".name", u.name, v.name);
                    d.field(q + ".unit", u.unit, v.unit);
                  });
           d.list(p + ".uniformBlocks", x.uniformBlocks, y.uniformBlocks,
                  [&](const std::string& q, const UniformBlockBinding& u,
                      const UniformBlockBinding& v) {
                    d.field(q + ".name", u.name, v.name);
                    d.field(q + ".binding", u.binding, v.binding);
                    d.field(q + ".size", u.size, v.size);
                  });
           d.list(p + ".uniforms", x.uniforms, y.uniforms,
                  [&](const std::string& q, const UniformSlot& u, const UniformSlot& v) {
                    d.field(q + ".name", u.name, v.name);
                    d.field(q + ".type", u.type, v.type);
                    d.field(q + ".arraySize", u.arraySize, v.arraySize);
                  });
           d.list(p + ".values", x.values, y.values,
                  [&](const std::string& q, const UniformValue& u, const UniformValue& v) {
                    d.field(q + ".name", u.name, v.name);
                    d.field(q + ".type", u.type, v.type);
                    d.field(q + ".arraySize", u.arraySize, v.arraySize);
                    d.list(q + ".data", u.data, v.data);
                  });
           d.field(p + ".variantKey", x.variantKey, y.variantKey);
         });

  d.list("noiseTexture", a.noiseTexture, b.noiseTexture);
  d.field("noiseSize", a.noiseSize, b.noiseSize);
  return d.result;
}

}  // namespace jcf::bundle
