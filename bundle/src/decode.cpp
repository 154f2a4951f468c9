// Section payload decoders. The field order here is the order docs/bundle.md lists and
// write.cpp writes. Minimum encoded sizes bound every count before a vector is reserved.
#include "decode.h"

#include <array>
#include <cstddef>
#include <string>

namespace jcf::bundle::detail {
namespace {

// Smallest encoding of each element (all strings empty, all vectors empty).
constexpr std::size_t kMinString = 4;
constexpr std::size_t kMinLight = 4 + 4 + 12 + 12 + 1 + 1 + 4;
constexpr std::size_t kMinTarget = 4 + 4 + 4 + 4;
constexpr std::size_t kMinPassInput = 4 + 4;
constexpr std::size_t kMinPass = 4 + 4 + 4 + 4 + 4 + 4 + 4 + 4 * 1 + 4 + 4;
constexpr std::size_t kMinProgram = 4 * 4 + 5 * 4;
constexpr std::size_t kMinAttribute = 4 + 4 + 4;
constexpr std::size_t kMinSampler = 4 + 4;
constexpr std::size_t kMinBlock = 4 + 4 + 4;
constexpr std::size_t kMinSlot = 4 + 4 + 4;
constexpr std::size_t kMinValue = 4 + 4 + 4 + 4;
constexpr std::size_t kFloat = 4;

std::string label(const char* what, std::size_t i) {
  return std::string(what) + " " + std::to_string(i);
}

void vec3(SectionReader& r, std::string_view field, std::array<float, 3>& v) {
  for (float& f : v) f = r.f32(field);
}

}  // namespace

void decodeMeta(SectionReader& r, Bundle& b) {
  b.compilerVersion = r.str("compilerVersion");
  b.sourceName = r.str("sourceName");
  r.bytes("sourceHash", b.sourceHash);
  r.expectEnd();
}

void decodeCamera(SectionReader& r, CameraData& c) {
  c.orthographic = r.boolean("orthographic");
  vec3(r, "background", c.background);
  c.fovDegrees = r.f32("fovDegrees");
  c.margin = r.f32("margin");
  vec3(r, "direction", c.direction);
  vec3(r, "up", c.up);
  r.expectEnd();
}

void decodeLights(SectionReader& r, std::vector<RuntimeLight>& lights) {
  std::uint32_t n = r.count("lights", kMinLight);
  lights.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("light", i));
    RuntimeLight& l = lights.emplace_back();
    l.slot = r.u32("slot");
    l.kind = r.enumeration<LightKind>("kind", "LightKind", 0, 1);
    vec3(r, "position", l.position);
    vec3(r, "color", l.color);
    l.movable = r.boolean("movable");
    l.castsShadow = r.boolean("castsShadow");
    l.shadowStrength = r.f32("shadowStrength");
  }
  r.expectEnd();
}

void decodeTargets(SectionReader& r, std::vector<Target>& targets) {
  std::uint32_t n = r.count("targets", kMinTarget);
  targets.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("target", i));
    Target& t = targets.emplace_back();
    t.name = r.str("name");
    SectionReader::Scope named(r, "'" + t.name + "'");
    t.format = r.enumeration<TargetFormat>("format", "TargetFormat", 1, 4);
    t.sizeDivisor = r.u32("sizeDivisor");
    t.fixedSize = r.u32("fixedSize");
  }
  r.expectEnd();
}

namespace {

void decodeProgram(SectionReader& r, Program& p) {
  p.variantKey = r.str("variantKey");
  p.vertexSource = r.str("vertexSource");
  p.fragmentSource = r.str("fragmentSource");
  std::uint32_t n = r.count("attributes", kMinAttribute);
  p.attributes.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("attribute", i));
    Attribute& a = p.attributes.emplace_back();
    a.name = r.str("name");
    a.location = r.u32("location");
    a.type = r.str("type");
  }
  n = r.count("samplers", kMinSampler);
  p.samplers.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("sampler", i));
    SamplerBinding& s = p.samplers.emplace_back();
    s.name = r.str("name");
    s.unit = r.u32("unit");
  }
  n = r.count("uniformBlocks", kMinBlock);
  p.uniformBlocks.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("uniform block", i));
    UniformBlockBinding& u = p.uniformBlocks.emplace_back();
    u.name = r.str("name");
    u.binding = r.u32("binding");
    u.size = r.u32("size");
  }
  n = r.count("uniforms", kMinSlot);
  p.uniforms.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("uniform", i));
    UniformSlot& u = p.uniforms.emplace_back();
    u.name = r.str("name");
    u.type = r.str("type");
    u.arraySize = r.u32("arraySize");
  }
  n = r.count("values", kMinValue);
  p.values.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("value", i));
    UniformValue& v = p.values.emplace_back();
    v.name = r.str("name");
    v.type = r.enumeration<ValueType>("type", "ValueType", 1, 6);
    v.arraySize = r.u32("arraySize");
    std::uint32_t floats = r.count("data", kFloat);
    v.data.reserve(floats);
    for (std::uint32_t k = 0; k < floats && !r.failed(); ++k) v.data.push_back(r.f32("data"));
  }
}

}  // namespace

void decodePrograms(SectionReader& r, std::vector<Program>& programs) {
  std::uint32_t n = r.count("programs", kMinProgram);
  programs.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("program", i));
    Program& p = programs.emplace_back();
    p.name = r.str("name");
    SectionReader::Scope named(r, "'" + p.name + "'");
    decodeProgram(r, p);
  }
  r.expectEnd();
}

void decodePasses(SectionReader& r, std::vector<Pass>& passes) {
  std::uint32_t n = r.count("passes", kMinPass);
  passes.reserve(n);
  for (std::uint32_t i = 0; i < n && !r.failed(); ++i) {
    SectionReader::Scope scope(r, label("pass", i));
    Pass& p = passes.emplace_back();
    p.name = r.str("name");
    SectionReader::Scope named(r, "'" + p.name + "'");
    p.kind = r.enumeration<PassKind>("kind", "PassKind", 1, 4);
    p.program = r.str("program");
    p.object = r.str("object");
    std::uint32_t targets = r.count("colorTargets", kMinString);
    p.colorTargets.reserve(targets);
    for (std::uint32_t k = 0; k < targets && !r.failed(); ++k) {
      p.colorTargets.push_back(r.str("colorTargets"));
    }
    p.depthTarget = r.str("depthTarget");
    std::uint32_t inputs = r.count("inputs", kMinPassInput);
    p.inputs.reserve(inputs);
    for (std::uint32_t k = 0; k < inputs && !r.failed(); ++k) {
      SectionReader::Scope in(r, label("input", k));
      PassInput& input = p.inputs.emplace_back();
      input.sampler = r.str("sampler");
      input.target = r.str("target");
    }
    p.clearColor = r.boolean("clearColor");
    p.clearDepth = r.boolean("clearDepth");
    p.depthTest = r.boolean("depthTest");
    p.depthWrite = r.boolean("depthWrite");
    p.cull = r.enumeration<CullMode>("cull", "CullMode", 0, 2);
    p.lightSlot = r.i32("lightSlot");
  }
  r.expectEnd();
}

void decodeNoise(SectionReader& r, Bundle& b) {
  b.noiseSize = r.u32("noiseSize");
  std::uint32_t n = r.count("noiseTexture", 1);
  b.noiseTexture.resize(n);
  r.bytes("noiseTexture", b.noiseTexture);
  r.expectEnd();
}

}  // namespace jcf::bundle::detail
