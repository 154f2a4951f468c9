#include "pipeline/compile_config.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "jcf/bundle/checksum.h"
#include "jcf/effects/noise.hpp"
#include "plan/surface_constants.h"
#include "variants/program_builder.h"

#ifndef JCF_VERSION
#define JCF_VERSION "0.0.0"
#endif

namespace jcf::pipeline {
namespace {

std::array<float, 3> linear(const Rgb8& c) {
  return {plan::toLinear(c.r), plan::toLinear(c.g), plan::toLinear(c.b)};
}

std::array<float, 3> toFloats(const Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

bundle::CameraData cameraData(const Camera& c) {
  bundle::CameraData out;
  out.orthographic = c.orthographic;
  out.background = linear(c.bgcolor);
  out.fovDegrees = static_cast<float>(c.fov);
  out.margin = static_cast<float>(c.margin);
  out.direction = toFloats(c.direction);
  out.up = toFloats(c.up);
  return out;
}

// Movable lights and shadow casters: the runtime needs their data; the rest is baked.
std::vector<bundle::RuntimeLight> runtimeLights(const Config& config) {
  std::vector<bundle::RuntimeLight> out;
  for (std::size_t slot = 0; slot < config.lights.size(); ++slot) {
    const Light& l = config.lights[slot];
    if (!l.movable && l.shadow == ShadowType::None) continue;
    bundle::RuntimeLight r;
    r.slot = static_cast<std::uint32_t>(slot);
    r.kind = l.type == LightType::Point ? bundle::LightKind::Point : bundle::LightKind::Directional;
    r.position = toFloats(l.position);
    auto c = linear(l.color);
    float k = static_cast<float>(l.intensity);
    r.color = {c[0] * k, c[1] * k, c[2] * k};
    r.movable = l.movable;
    r.castsShadow = l.shadow != ShadowType::None;
    r.shadowStrength = static_cast<float>(l.strength);
    out.push_back(r);
  }
  return out;
}

bool sameCode(const bundle::Program& a, const bundle::Program& b) {
  return a.vertexSource == b.vertexSource && a.fragmentSource == b.fragmentSource &&
         a.values.size() == b.values.size() &&
         std::equal(a.values.begin(), a.values.end(), b.values.begin(),
                    [](const bundle::UniformValue& x, const bundle::UniformValue& y) {
                      return x.name == y.name && x.data == y.data;
                    });
}

}  // namespace

CompileOutput compileConfig(const Config& config, std::string_view sourceText,
                            const std::string& sourceName) {
  CompileOutput out;
  out.plan = plan::planFrame(config);
  bundle::Bundle& b = out.bundle;
  b.compilerVersion = std::string("jcfc ") + JCF_VERSION;
  b.sourceName = sourceName;
  b.sourceHash = bundle::sha256(
      std::span(reinterpret_cast<const std::uint8_t*>(sourceText.data()), sourceText.size()));
  b.camera = cameraData(config.camera);
  b.lights = runtimeLights(config);
  b.targets = out.plan.targets;
  b.passes = out.plan.passes;
  // The target named "noise" is not rendered: the runtime uploads the bundle's noise texture.
  for (const auto& t : b.targets)
    if (t.name == "noise") {
      b.noiseSize = t.fixedSize;
      b.noiseTexture = effects::noiseTextureRgba8(t.fixedSize);
    }

  variants::ProgramBuilder builder;
  std::map<std::string, std::string> renamed;  // duplicate variant -> the one kept
  for (const auto& request : out.plan.programs) {
    auto built = builder.build(request);
    for (auto& d : built.diagnostics) out.diagnostics.push_back(d);
    if (!built.ok()) continue;
    auto same = std::find_if(b.programs.begin(), b.programs.end(), [&](const bundle::Program& p) {
      return sameCode(p, built.value.program);
    });
    if (same != b.programs.end()) {
      renamed[request.name] = same->name;
      for (auto& cp : out.programs)
        if (cp.name == same->name) cp.aliases.push_back(request.name);
      continue;
    }
    b.programs.push_back(built.value.program);
    out.programs.push_back({request.name,
                            std::move(built.value.vertexSpirv),
                            std::move(built.value.fragmentSpirv),
                            {}});
  }
  for (auto& pass : b.passes)
    if (auto it = renamed.find(pass.program); it != renamed.end()) pass.program = it->second;
  return out;
}

}  // namespace jcf::pipeline
