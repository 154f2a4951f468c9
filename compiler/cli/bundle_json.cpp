#include "cli/bundle_json.h"

#include <cstdio>

namespace jcf::cli {
namespace {

using ojson = nlohmann::ordered_json;

std::string hex(const std::array<std::uint8_t, 32>& bytes) {
  std::string out;
  char buffer[3];
  for (auto b : bytes) {
    std::snprintf(buffer, sizeof buffer, "%02x", b);
    out += buffer;
  }
  return out;
}

const char* formatName(bundle::TargetFormat f) {
  switch (f) {
    case bundle::TargetFormat::Rgba8:
      return "rgba8";
    case bundle::TargetFormat::Rgba16F:
      return "rgba16f";
    case bundle::TargetFormat::Depth24:
      return "depth24";
    case bundle::TargetFormat::R8:
      return "r8";
  }
  return "?";
}

const char* kindName(bundle::PassKind k) {
  switch (k) {
    case bundle::PassKind::Shadow:
      return "shadow";
    case bundle::PassKind::Surface:
      return "surface";
    case bundle::PassKind::Hull:
      return "hull";
    case bundle::PassKind::Fullscreen:
      return "fullscreen";
  }
  return "?";
}

const char* cullName(bundle::CullMode c) {
  switch (c) {
    case bundle::CullMode::None:
      return "none";
    case bundle::CullMode::Back:
      return "back";
    case bundle::CullMode::Front:
      return "front";
  }
  return "?";
}

}  // namespace

ojson toJson(const bundle::Bundle& b) {
  ojson out;
  out["compiler"] = b.compilerVersion;
  out["source"] = {{"name", b.sourceName}, {"sha256", hex(b.sourceHash)}};
  out["camera"] = {{"orthographic", b.camera.orthographic},
                   {"background", b.camera.background},
                   {"fov", b.camera.fovDegrees},
                   {"margin", b.camera.margin},
                   {"direction", b.camera.direction},
                   {"up", b.camera.up}};
  ojson lights = ojson::array();
  for (const auto& l : b.lights)
    lights.push_back({{"slot", l.slot},
                      {"type", l.kind == bundle::LightKind::Point ? "point" : "directional"},
                      {"position", l.position},
                      {"color", l.color},
                      {"movable", l.movable},
                      {"shadow", l.castsShadow},
                      {"strength", l.shadowStrength}});
  out["lights"] = lights;
  ojson targets = ojson::array();
  for (const auto& t : b.targets) {
    ojson j{{"name", t.name}, {"format", formatName(t.format)}};
    if (t.fixedSize)
      j["size"] = {t.fixedSize, t.fixedSize};
    else
      j["divisor"] = t.sizeDivisor;
    targets.push_back(j);
  }
  out["targets"] = targets;
  ojson passes = ojson::array();
  for (const auto& p : b.passes) {
    ojson inputs = ojson::array();
    for (const auto& i : p.inputs) inputs.push_back({{"sampler", i.sampler}, {"target", i.target}});
    ojson j{{"name", p.name},
            {"kind", kindName(p.kind)},
            {"program", p.program},
            {"object", p.object},
            {"colorTargets", p.colorTargets},
            {"depthTarget", p.depthTarget},
            {"inputs", inputs},
            {"clearColor", p.clearColor},
            {"clearDepth", p.clearDepth},
            {"depthTest", p.depthTest},
            {"depthWrite", p.depthWrite},
            {"cull", cullName(p.cull)}};
    if (p.lightSlot >= 0) j["lightSlot"] = p.lightSlot;
    passes.push_back(j);
  }
  out["passes"] = passes;
  ojson programs = ojson::array();
  for (const auto& p : b.programs) {
    ojson attributes = ojson::array(), samplers = ojson::array(), uniforms = ojson::array(),
          blocks = ojson::array(), values = ojson::array();
    for (const auto& a : p.attributes)
      attributes.push_back({{"name", a.name}, {"location", a.location}, {"type", a.type}});
    for (const auto& s : p.samplers) samplers.push_back({{"name", s.name}, {"unit", s.unit}});
    for (const auto& u : p.uniforms)
      uniforms.push_back({{"name", u.name}, {"type", u.type}, {"arraySize", u.arraySize}});
    for (const auto& u : p.uniformBlocks)
      blocks.push_back({{"name", u.name}, {"binding", u.binding}, {"size", u.size}});
    for (const auto& v : p.values)
      values.push_back({{"name", v.name}, {"arraySize", v.arraySize}, {"data", v.data}});
    programs.push_back({{"name", p.name},
                        {"variantKey", p.variantKey},
                        {"attributes", attributes},
                        {"samplers", samplers},
                        {"uniformBlocks", blocks},
                        {"uniforms", uniforms},
                        {"values", values},
                        {"vertexSource", p.vertexSource},
                        {"fragmentSource", p.fragmentSource}});
  }
  out["programs"] = programs;
  out["noise"] = {{"size", b.noiseSize}, {"bytes", b.noiseTexture.size()}};
  return out;
}

}  // namespace jcf::cli
