#include "report/fix_suggestions.h"

#include <cmath>

#include "plan/frame_plan.h"

namespace jcf::report {
namespace {

std::string num(double v) { return jcf::shortestNumber(v); }

}  // namespace

std::vector<Candidate> candidateFixes(const Config& config, const std::string& shaderName) {
  std::vector<Candidate> out;
  for (std::size_t i = 0; i < config.shaders.size(); ++i) {
    const ShaderDef& s = config.shaders[i];
    if (!s.used || (!shaderName.empty() && s.name != shaderName)) continue;
    std::string base = "/shaders/" + std::to_string(i) + "/properties/";
    std::string who = "\"" + s.name + "\" ";
    auto change = [&](const std::string& key, const std::string& from, const std::string& to,
                      auto&& apply) {
      Config c = config;
      apply(c.shaders[i].properties);
      out.push_back({who + key + " " + from + " -> " + to, base + key, std::move(c)});
    };
    if (s.kind == ShaderKind::SsaoPost) {
      const auto& p = std::get<SsaoProperties>(s.properties);
      if (p.samples > 4)
        change("samples", std::to_string(p.samples), std::to_string(p.samples / 2),
               [&](ShaderProperties& q) { std::get<SsaoProperties>(q).samples = p.samples / 2; });
      if (p.blur > 2)
        change("blur", std::to_string(p.blur), "2",
               [](ShaderProperties& q) { std::get<SsaoProperties>(q).blur = 2; });
      if (p.resolution == Resolution::Full)
        change("resolution", "\"full\"", "\"half\"", [](ShaderProperties& q) {
          std::get<SsaoProperties>(q).resolution = Resolution::Half;
        });
    } else if (s.kind == ShaderKind::DofPost) {
      const auto& p = std::get<DofProperties>(s.properties);
      if (p.resolution == Resolution::Full)
        change("resolution", "\"full\"", "\"half\"", [](ShaderProperties& q) {
          std::get<DofProperties>(q).resolution = Resolution::Half;
        });
      if (p.far_blur > 2)
        change("far_blur", num(p.far_blur), num(p.far_blur / 2),
               [&](ShaderProperties& q) { std::get<DofProperties>(q).far_blur = p.far_blur / 2; });
      if (p.near_blur > 2)
        change("near_blur", num(p.near_blur), num(p.near_blur / 2), [&](ShaderProperties& q) {
          std::get<DofProperties>(q).near_blur = p.near_blur / 2;
        });
    } else if (s.kind == ShaderKind::Toon) {
      const auto& p = std::get<ToonProperties>(s.properties);
      if (p.exponent != 1.0)
        change("exponent", num(p.exponent), "1",
               [](ShaderProperties& q) { std::get<ToonProperties>(q).exponent = 1.0; });
      if (p.hull_size > 0)
        change("hull_size", num(p.hull_size), "0",
               [](ShaderProperties& q) { std::get<ToonProperties>(q).hull_size = 0.0; });
      if (p.outline_bias > 0)
        change("outline_bias", num(p.outline_bias), "0",
               [](ShaderProperties& q) { std::get<ToonProperties>(q).outline_bias = 0.0; });
    }
  }
  // Lights cost every surface program: fewer soft taps (back to the measured default), harden
  // shadows, then drop them.
  for (std::size_t i = 0; i < config.lights.size(); ++i) {
    const Light& l = config.lights[i];
    std::string pointer = "/lights/" + std::to_string(i) + "/shadow";
    if (l.shadow == ShadowType::Soft && l.shadow_taps > kDefaultShadowTaps) {
      Config c = config;
      c.lights[i].shadow_taps = kDefaultShadowTaps;
      out.push_back({"light " + std::to_string(i) + " shadow_taps " +
                         std::to_string(l.shadow_taps) + " -> " +
                         std::to_string(kDefaultShadowTaps),
                     pointer + "_taps", std::move(c)});
    }
    if (l.shadow == ShadowType::Soft) {
      Config c = config;
      c.lights[i].shadow = ShadowType::Hard;
      out.push_back(
          {"light " + std::to_string(i) + " shadow \"soft\" -> \"hard\"", pointer, std::move(c)});
    }
    if (l.shadow != ShadowType::None) {
      Config c = config;
      c.lights[i].shadow = ShadowType::None;
      out.push_back({"light " + std::to_string(i) + " shadow \"" + std::string(toString(l.shadow)) +
                         "\" -> \"none\"",
                     pointer, std::move(c)});
    }
  }
  // MSAA costs the frame (its resolve), not a program: fewer samples, then none.
  if (shaderName.empty())
    for (int fewer = config.camera.msaa / 2; fewer >= 1; fewer /= 2) {
      Config c = config;
      c.camera.msaa = fewer;
      out.push_back(
          {"camera msaa " + std::to_string(config.camera.msaa) + " -> " + std::to_string(fewer),
           "/camera/msaa", std::move(c)});
    }
  return out;
}

}  // namespace jcf::report
