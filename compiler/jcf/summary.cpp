#include "jcf/summary.h"

#include <charconv>
#include <type_traits>

#include "jcf/number_text.h"

namespace jcf {
namespace {

using ojson = nlohmann::ordered_json;

ojson rgb(const Rgb8& c) { return ojson::array({c.r, c.g, c.b}); }
ojson vec(const Vec3& v) { return ojson::array({v.x, v.y, v.z}); }

ojson propertiesJson(const ShaderProperties& properties) {
  return std::visit(
      [](const auto& p) -> ojson {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, BasicProperties>) {
          ojson o{{"smoothness", p.smoothness}, {"metallic", p.metallic}};
          o["color"] = p.color ? rgb(*p.color) : ojson(nullptr);
          return o;
        } else if constexpr (std::is_same_v<T, ToonProperties>) {
          ojson o{{"scale", p.scale},        {"bias", p.bias},
                  {"exponent", p.exponent},  {"steps", p.steps},
                  {"color", rgb(p.color)},   {"outline_bias", p.outline_bias},
                  {"hull_size", p.hull_size}};
          o["albedo"] = p.albedo ? rgb(*p.albedo) : ojson(nullptr);
          return o;
        } else if constexpr (std::is_same_v<T, SsaoProperties>) {
          return ojson{{"samples", p.samples},
                       {"radius", p.radius},
                       {"intensity", p.intensity},
                       {"bias", p.bias},
                       {"blur", p.blur},
                       {"noise_size", p.noise_size},
                       {"resolution", toString(p.resolution)}};
        } else {
          return ojson{{"layers", p.layers},
                       {"near_blur", p.near_blur},
                       {"far_blur", p.far_blur},
                       {"resolution", toString(p.resolution)}};
        }
      },
      properties);
}

std::string num(double v) { return shortestNumber(v); }

std::string rgbText(const Rgb8& c) {
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

std::string describeShader(const ShaderDef& s) {
  std::string out = std::string(toString(s.kind));
  ojson props = propertiesJson(s.properties);
  std::string list;
  for (const auto& [key, value] : props.items()) {
    if (value.is_null()) continue;
    list += (list.empty() ? "" : ", ") + key + " " + value.dump();
  }
  return out + " (" + list + ")";
}

}  // namespace

ojson toJson(const Config& config) {
  ojson out;
  const Camera& c = config.camera;
  out["camera"] = {{"orthographic", c.orthographic},
                   {"bgcolor", rgb(c.bgcolor)},
                   {"fov", c.fov},
                   {"margin", c.margin},
                   {"direction", vec(c.direction)},
                   {"up", vec(c.up)}};
  if (c.msaa > 0) out["camera"]["msaa"] = c.msaa;
  ojson mapping = ojson::object();
  for (const auto& m : config.mapping.objects) mapping[m.object] = m.shader;
  mapping["post_effects"] = config.mapping.post_effects;
  out["mapping"] = mapping;
  ojson shaders = ojson::array();
  for (const auto& s : config.shaders)
    shaders.push_back({{"name", s.name},
                       {"shader", toString(s.kind)},
                       {"used", s.used},
                       {"properties", propertiesJson(s.properties)}});
  out["shaders"] = shaders;
  ojson lights = ojson::array();
  for (const auto& l : config.lights)
    lights.push_back({{"type", toString(l.type)},
                      {"position", vec(l.position)},
                      {"color", rgb(l.color)},
                      {"intensity", l.intensity},
                      {"shadow", toString(l.shadow)},
                      {"strength", l.strength},
                      {"shadow_map", shadowMapSize(l)},
                      {"shadow_taps", l.shadow_taps},
                      {"movable", l.movable}});
  out["lights"] = lights;
  return out;
}

std::string summarize(const Config& config) {
  const Camera& c = config.camera;
  std::string out = "  camera: " + std::string(c.orthographic ? "orthographic" : "perspective");
  if (!c.orthographic) out += ", fov " + num(c.fov) + " deg";
  out += ", margin " + num(c.margin) + ", background " + rgbText(c.bgcolor);
  if (c.msaa > 0) out += ", msaa " + std::to_string(c.msaa) + "x";
  out += "\n";
  for (const auto& m : config.mapping.objects)
    out += "  " + m.object + " -> " + m.shader + ": " +
           describeShader(*config.findShader(m.shader)) + "\n";
  out += "  post effects:";
  if (config.mapping.post_effects.empty()) out += " none";
  for (std::size_t i = 0; i < config.mapping.post_effects.size(); ++i) {
    const std::string& name = config.mapping.post_effects[i];
    out += std::string(i ? "\n    then " : " ") + name + ": " +
           describeShader(*config.findShader(name));
  }
  out += "\n  lights: " + std::to_string(config.lights.size()) + "\n";
  for (const auto& l : config.lights) {
    out += "    " + std::string(toString(l.type)) + " at [" + num(l.position.x) + ", " +
           num(l.position.y) + ", " + num(l.position.z) + "], colour " + rgbText(l.color) +
           ", intensity " + num(l.intensity) + ", shadow " + std::string(toString(l.shadow));
    if (l.shadow != ShadowType::None)
      out += " strength " + num(l.strength) + " map " + std::to_string(shadowMapSize(l));
    if (l.shadow == ShadowType::Soft) out += " taps " + std::to_string(l.shadow_taps);
    out += l.movable ? ", movable\n" : ", fixed\n";
  }
  for (const auto& s : config.shaders)
    if (!s.used) out += "  unused: " + s.name + " (" + std::string(toString(s.kind)) + ")\n";
  return out;
}

}  // namespace jcf
