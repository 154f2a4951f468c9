#pragma once
// The bundle's field lists: the single description of what each struct stores and in which
// order. The writer, the reader, firstDifference, the generic validation (enum values) and the
// inspect JSON all walk these lists, so adding a field to a struct is one edit here (and the
// byte-by-byte table in docs/bundle.md, which follows this order).
//
// A field list is a function template over a visitor and one or more objects of the struct:
//
//   visitFields(v, target)        calls v("name", target.name), v("format", target.format), ...
//   visitFields(v, a, b)          calls v("name", a.name, b.name), ... (comparisons)
//
// const and non-const objects both work. visitSections does the same for the whole Bundle, one
// v.section(tag, fields) call per file section, where `fields(f)` visits that section's fields
// with any field visitor f.
//
// Field types and their encoding (docs/bundle.md): bool (u8), std::uint8_t, std::uint32_t,
// std::int32_t, float (u32 bit pattern), a bundle enum (u32), std::string (u32 length, bytes),
// std::array<T, N> (N elements, no count), std::vector<T> (u32 count, elements), and a struct
// with a field list (its fields in order, nothing around them).

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/bundle/format.h"

namespace jcf::bundle {

// ---- Enums: the valid values and their lower-case spelling (JSON, messages) ----

template <class E>
struct EnumValue {
  E value;
  std::string_view spelling;
};

// Specialized for every enum stored in a bundle: `name` (the C++ type name, for messages) and
// `values` (every valid value, ascending).
template <class E>
struct EnumTraits;

template <>
struct EnumTraits<TargetFormat> {
  static constexpr std::string_view name = "TargetFormat";
  static constexpr std::array<EnumValue<TargetFormat>, 6> values{
      {{TargetFormat::Rgba8, "rgba8"},
       {TargetFormat::Rgba16F, "rgba16f"},
       {TargetFormat::Depth24, "depth24"},
       {TargetFormat::R8, "r8"},
       {TargetFormat::Srgba8, "srgba8"},
       {TargetFormat::Depth16, "depth16"}}};
};

template <>
struct EnumTraits<TargetRole> {
  static constexpr std::string_view name = "TargetRole";
  static constexpr std::array<EnumValue<TargetRole>, 3> values{{{TargetRole::Rendered, "rendered"},
                                                                {TargetRole::Output, "output"},
                                                                {TargetRole::NoiseData, "noise"}}};
};

template <>
struct EnumTraits<PassKind> {
  static constexpr std::string_view name = "PassKind";
  static constexpr std::array<EnumValue<PassKind>, 5> values{{{PassKind::Shadow, "shadow"},
                                                              {PassKind::Surface, "surface"},
                                                              {PassKind::Hull, "hull"},
                                                              {PassKind::Fullscreen, "fullscreen"},
                                                              {PassKind::Resolve, "resolve"}}};
};

template <>
struct EnumTraits<DrawObject> {
  static constexpr std::string_view name = "DrawObject";
  static constexpr std::array<EnumValue<DrawObject>, 5> values{
      {{DrawObject::FullscreenTriangle, "fullscreen-triangle"},
       {DrawObject::Atoms, "atoms"},
       {DrawObject::Connectors, "connectors"},
       {DrawObject::DrawnBounds, "drawn-bounds"},
       {DrawObject::ConnectorQuads, "connector-quads"}}};
};

template <>
struct EnumTraits<CullMode> {
  static constexpr std::string_view name = "CullMode";
  static constexpr std::array<EnumValue<CullMode>, 3> values{
      {{CullMode::None, "none"}, {CullMode::Back, "back"}, {CullMode::Front, "front"}}};
};

template <>
struct EnumTraits<Filter> {
  static constexpr std::string_view name = "Filter";
  static constexpr std::array<EnumValue<Filter>, 2> values{
      {{Filter::Nearest, "nearest"}, {Filter::Linear, "linear"}}};
};

template <>
struct EnumTraits<Wrap> {
  static constexpr std::string_view name = "Wrap";
  static constexpr std::array<EnumValue<Wrap>, 2> values{
      {{Wrap::ClampToEdge, "clamp-to-edge"}, {Wrap::Repeat, "repeat"}}};
};

template <>
struct EnumTraits<DepthCompare> {
  static constexpr std::string_view name = "DepthCompare";
  static constexpr std::array<EnumValue<DepthCompare>, 2> values{
      {{DepthCompare::None, "none"}, {DepthCompare::LessOrEqual, "less-or-equal"}}};
};

template <>
struct EnumTraits<ColorClear> {
  static constexpr std::string_view name = "ColorClear";
  static constexpr std::array<EnumValue<ColorClear>, 3> values{
      {{ColorClear::Keep, "keep"},
       {ColorClear::Background, "background"},
       {ColorClear::Transparent, "transparent"}}};
};

template <>
struct EnumTraits<ValueType> {
  static constexpr std::string_view name = "ValueType";
  static constexpr std::array<EnumValue<ValueType>, 6> values{{{ValueType::Float, "float"},
                                                               {ValueType::Vec2, "vec2"},
                                                               {ValueType::Vec3, "vec3"},
                                                               {ValueType::Vec4, "vec4"},
                                                               {ValueType::Int, "int"},
                                                               {ValueType::Mat4, "mat4"}}};
};

template <>
struct EnumTraits<UniformMeaning> {
  static constexpr std::string_view name = "UniformMeaning";
  static constexpr std::array<EnumValue<UniformMeaning>, 10> values{
      {{UniformMeaning::ModelView, "model-view"},
       {UniformMeaning::Projection, "projection"},
       {UniformMeaning::MoleculeFrame, "molecule-frame"},
       {UniformMeaning::NearFar, "near-far"},
       {UniformMeaning::ProjectionScale, "projection-scale"},
       {UniformMeaning::TexelSize, "texel-size"},
       {UniformMeaning::LightPosition, "light-position"},
       {UniformMeaning::LightColor, "light-color"},
       {UniformMeaning::ShadowMatrix, "shadow-matrix"},
       {UniformMeaning::DrawnSphere, "drawn-sphere"}}};
};

template <>
struct EnumTraits<LightKind> {
  static constexpr std::string_view name = "LightKind";
  static constexpr std::array<EnumValue<LightKind>, 2> values{
      {{LightKind::Point, "point"}, {LightKind::Directional, "directional"}}};
};

template <class E>
concept BundleEnum = std::is_enum_v<E> && requires {
  EnumTraits<E>::name;
  EnumTraits<E>::values;
};

// The spelling of `e`, or "" when `e` is not one of the listed values.
template <BundleEnum E>
constexpr std::string_view spelling(E e) {
  for (const EnumValue<E>& v : EnumTraits<E>::values) {
    if (v.value == e) return v.spelling;
  }
  return {};
}

template <BundleEnum E>
constexpr bool isValid(E e) {
  return !spelling(e).empty();
}

// The valid values as text for messages, e.g. "1 rgba8, 2 rgba16f, 3 depth24, 4 r8".
template <BundleEnum E>
std::string validValues() {
  std::string s;
  for (const EnumValue<E>& v : EnumTraits<E>::values) {
    if (!s.empty()) s += ", ";
    s += std::to_string(static_cast<std::uint32_t>(v.value)) + " " + std::string(v.spelling);
  }
  return s;
}

// ---- Field lists ----

// S is T or const T: lets one field list serve readers and writers.
template <class S, class T>
concept Self = std::same_as<std::remove_const_t<S>, T>;

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, CameraData> && ...)) constexpr void visitFields(V& v,
                                                                                      S&... c) {
  v("orthographic", c.orthographic...);
  v("background", c.background...);
  v("fovDegrees", c.fovDegrees...);
  v("margin", c.margin...);
  v("direction", c.direction...);
  v("up", c.up...);
  v("hullReach", c.hullReach...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, RuntimeLight> && ...)) constexpr void visitFields(V& v,
                                                                                        S&... l) {
  v("slot", l.slot...);
  v("kind", l.kind...);
  v("position", l.position...);
  v("color", l.color...);
  v("movable", l.movable...);
  v("castsShadow", l.castsShadow...);
  v("shadowStrength", l.shadowStrength...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, Target> && ...)) constexpr void visitFields(V& v, S&... t) {
  v("name", t.name...);
  v("format", t.format...);
  v("role", t.role...);
  v("sizeDivisor", t.sizeDivisor...);
  v("fixedSize", t.fixedSize...);
  v("samples", t.samples...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, SamplerState> && ...)) constexpr void visitFields(V& v,
                                                                                        S&... s) {
  v("filter", s.filter...);
  v("wrap", s.wrap...);
  v("compare", s.compare...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, PassInput> && ...)) constexpr void visitFields(V& v,
                                                                                     S&... i) {
  v("sampler", i.sampler...);
  v("target", i.target...);
  v("state", i.state...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 &&
         (Self<S, ColorAttachment> && ...)) constexpr void visitFields(V& v, S&... c) {
  v("target", c.target...);
  v("clear", c.clear...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, Resolve> && ...)) constexpr void visitFields(V& v, S&... r) {
  v("source", r.source...);
  v("destination", r.destination...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, Pass> && ...)) constexpr void visitFields(V& v, S&... p) {
  v("name", p.name...);
  v("kind", p.kind...);
  v("program", p.program...);
  v("object", p.object...);
  v("colorTargets", p.colorTargets...);
  v("depthTarget", p.depthTarget...);
  v("inputs", p.inputs...);
  v("clearDepth", p.clearDepth...);
  v("depthTest", p.depthTest...);
  v("depthWrite", p.depthWrite...);
  v("cull", p.cull...);
  v("lightSlot", p.lightSlot...);
  v("alphaToCoverage", p.alphaToCoverage...);
  v("resolves", p.resolves...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, RenderPass> && ...)) constexpr void visitFields(V& v,
                                                                                      S&... r) {
  v("firstPass", r.firstPass...);
  v("passCount", r.passCount...);
  v("invalidate", r.invalidate...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, UniformValue> && ...)) constexpr void visitFields(V& v,
                                                                                        S&... u) {
  v("name", u.name...);
  v("type", u.type...);
  v("arraySize", u.arraySize...);
  v("data", u.data...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, Attribute> && ...)) constexpr void visitFields(V& v,
                                                                                     S&... a) {
  v("name", a.name...);
  v("location", a.location...);
  v("type", a.type...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, SamplerBinding> && ...)) constexpr void visitFields(V& v,
                                                                                          S&... s) {
  v("name", s.name...);
  v("type", s.type...);
  v("unit", s.unit...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 &&
         (Self<S, UniformBlockBinding> && ...)) constexpr void visitFields(V& v, S&... u) {
  v("name", u.name...);
  v("binding", u.binding...);
  v("size", u.size...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, UniformSlot> && ...)) constexpr void visitFields(V& v,
                                                                                       S&... u) {
  v("name", u.name...);
  v("type", u.type...);
  v("arraySize", u.arraySize...);
  v("meaning", u.meaning...);
  v("argument", u.argument...);
}

template <class V, class... S>
requires(sizeof...(S) > 0 && (Self<S, Program> && ...)) constexpr void visitFields(V& v, S&... p) {
  v("name", p.name...);
  v("vertexSource", p.vertexSource...);
  v("fragmentSource", p.fragmentSource...);
  v("attributes", p.attributes...);
  v("samplers", p.samplers...);
  v("uniformBlocks", p.uniformBlocks...);
  v("uniforms", p.uniforms...);
  v("values", p.values...);
  v("variantKey", p.variantKey...);
}

// The whole bundle, section by section in the order the writer writes them (this order must
// match format::kRequiredSections; a test checks it).
template <class V, class... B>
requires(sizeof...(B) > 0 && (Self<B, Bundle> && ...)) constexpr void visitSections(V& v, B&... b) {
  v.section(format::kMeta, [&](auto& f) {
    f("compilerVersion", b.compilerVersion...);
    f("sourceName", b.sourceName...);
    f("sourceHash", b.sourceHash...);
  });
  v.section(format::kCamera, [&](auto& f) { f("camera", b.camera...); });
  v.section(format::kLights, [&](auto& f) { f("lights", b.lights...); });
  v.section(format::kTargets, [&](auto& f) { f("targets", b.targets...); });
  v.section(format::kPrograms, [&](auto& f) { f("programs", b.programs...); });
  v.section(format::kPasses, [&](auto& f) {
    f("passes", b.passes...);
    f("renderPasses", b.renderPasses...);
  });
  v.section(format::kNoise, [&](auto& f) {
    f("noiseSize", b.noiseSize...);
    f("noiseTexture", b.noiseTexture...);
  });
}

// ---- Field type classification, for visitors ----

namespace fields_detail {
struct AnyField {
  template <class... T>
  void operator()(std::string_view, T&...) {}
};
template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
}  // namespace fields_detail

// A struct with a field list.
template <class T>
concept Record = requires(fields_detail::AnyField& v, T& t) {
  visitFields(v, t);
};
template <class T>
concept FixedArray = fields_detail::IsArray<std::remove_const_t<T>>::value;
template <class T>
concept Vector = fields_detail::IsVector<std::remove_const_t<T>>::value;
// One fixed-size scalar encoding: bool, u8, u32, i32, f32.
template <class T>
concept Scalar = std::same_as<T, bool> || std::same_as<T, std::uint8_t> ||
    std::same_as<T, std::uint32_t> || std::same_as<T, std::int32_t> || std::same_as<T, float>;

// ---- Minimum encoded sizes, from the field lists ----

// Bytes `T` takes at least in a file (every string and vector empty). Readers bound element
// counts with it before reserving memory.
template <class T>
constexpr std::size_t minEncodedSize();

namespace fields_detail {
struct MinSize {
  std::size_t total = 0;
  template <class T>
  constexpr void operator()(std::string_view, const T&) {
    total += minEncodedSize<T>();
  }
};
}  // namespace fields_detail

template <class T>
constexpr std::size_t minEncodedSize() {
  if constexpr (std::same_as<T, bool> || std::same_as<T, std::uint8_t>) {
    return 1;
  } else if constexpr (Scalar<T> || BundleEnum<T>) {
    return 4;
  } else if constexpr (std::same_as<T, std::string> || Vector<T>) {
    return 4;  // the length or count
  } else if constexpr (FixedArray<T>) {
    return std::tuple_size_v<T> * minEncodedSize<typename T::value_type>();
  } else {
    static_assert(Record<T>, "a field type the bundle format does not encode");
    fields_detail::MinSize size;
    T value{};  // not const: GCC 12 rejects a const std::string in constant evaluation
    visitFields(size, value);
    return size.total;
  }
}

}  // namespace jcf::bundle
