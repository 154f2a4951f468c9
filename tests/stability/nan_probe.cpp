#include "nan_probe.h"

#include <memory>
#include <regex>

#include "jcf/bundle/executable.h"
#include "jcf/bundle/lookup.h"
#include "jcf/render/renderer.h"

namespace jcf::stability {
namespace {

constexpr const char* kProbedMain = "jcfProbedMain";
constexpr const char* kProbeDepth = "jcfProbeDepth";

struct Output {
  std::string type, name;
};

// Outputs the shader assigns somewhere: reading one it never writes would be undefined.
std::vector<Output> writtenOutputs(const std::string& source) {
  std::vector<Output> outputs;
  static const std::regex declaration(R"(\bout\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*;)");
  for (auto it = std::sregex_iterator(source.begin(), source.end(), declaration);
       it != std::sregex_iterator(); ++it) {
    std::string name = (*it)[2];
    std::regex write("\\b" + name + R"((\.\w+|\[\d+\])?\s*[-+*/]?=[^=])");
    if (std::regex_search(source, write)) outputs.push_back({(*it)[1], name});
  }
  return outputs;
}

std::string notFinite(const Output& o) {
  bool scalar = o.type == "float";
  return scalar ? "(isnan(" + o.name + ") || isinf(" + o.name + "))"
                : "(any(isnan(" + o.name + ")) || any(isinf(" + o.name + ")))";
}

}  // namespace

std::string probeFragment(const std::string& source) {
  std::string s = source;
  static const std::regex mainDecl(R"(\bvoid\s+main\s*\(\s*\))");
  s = std::regex_replace(s, mainDecl, std::string("void ") + kProbedMain + "()");
  bool depth = s.find("gl_FragDepth") != std::string::npos;
  if (depth) s = std::regex_replace(s, std::regex(R"(\bgl_FragDepth\b)"), kProbeDepth);
  // The depth stand-in has to be declared before the renamed main uses it.
  std::size_t at = s.find("void " + std::string(kProbedMain));
  if (depth) s.insert(at, std::string("highp float ") + kProbeDepth + " = 0.0;\n");
  std::vector<Output> outputs = writtenOutputs(s);
  std::string check = "false";
  for (const auto& o : outputs) check += " || " + notFinite(o);
  if (depth) check += std::string(" || isnan(") + kProbeDepth + ") || isinf(" + kProbeDepth + ")";
  s += "\nvoid main()\n{\n    " + std::string(kProbedMain) + "();\n";
  s += "    bool jcfBad = " + check + ";\n";
  // A flagged fragment must survive the depth test (a NaN depth fails it): depth 0 wins.
  if (depth) s += std::string("    gl_FragDepth = jcfBad ? 0.0 : ") + kProbeDepth + ";\n";
  for (const auto& o : outputs) s += "    " + o.name + " = " + o.type + "(jcfBad ? 1.0 : 0.0);\n";
  s += "}\n";
  return s;
}

bundle::Bundle probeBundle(const bundle::Bundle& b, std::size_t pass) {
  bundle::Bundle out = b;
  out.passes.resize(pass + 1);
  bundle::Pass& probed = out.passes[pass];
  // Cleared pixels read 0 (not flagged); pixels an earlier pass drew into the same target
  // are cleared too so that they cannot look flagged.
  out.camera.background = {0, 0, 0};
  for (auto& a : probed.colorTargets) a.clear = bundle::ColorClear::Background;
  // The probe is a program of its own: an earlier pass may still use the original.
  bundle::Program copy = b.programs.at(probed.program);
  copy.name += ".probe";
  copy.fragmentSource = probeFragment(copy.fragmentSource);
  probed.program = static_cast<std::uint32_t>(out.programs.size());
  out.programs.push_back(std::move(copy));
  // Cut short, the frame may no longer reach the output, which a runnable bundle must write:
  // then a last pass fills it with black (the probe reads the probed pass's own targets).
  const std::uint32_t output = bundle::outputTarget(out);
  for (const auto& p : out.passes)
    for (const auto& a : p.colorTargets)
      if (a.target == output) {
        out.renderPasses = bundle::separateRenderPasses(out);
        return out;
      }
  bundle::Program black;
  black.name = "probe.output";
  black.vertexSource =
      "#version 300 es\nvoid main() { gl_Position = vec4(vec2(gl_VertexID == 1 ? 3.0 : -1.0, "
      "gl_VertexID == 2 ? 3.0 : -1.0), 0.0, 1.0); }\n";
  black.fragmentSource =
      "#version 300 es\nprecision mediump float;\nlayout(location = 0) out vec4 o;\nvoid main() "
      "{ o = vec4(0.0, 0.0, 0.0, 1.0); }\n";
  bundle::Pass fill;
  fill.name = "probe.output";
  fill.kind = bundle::PassKind::Fullscreen;
  fill.program = static_cast<std::uint32_t>(out.programs.size());
  fill.colorTargets = {{output, bundle::ColorClear::Keep}};
  fill.depthTest = fill.depthWrite = false;
  fill.cull = bundle::CullMode::None;
  out.programs.push_back(std::move(black));
  out.passes.push_back(fill);
  out.renderPasses = bundle::separateRenderPasses(out);
  return out;
}

std::size_t ProbeReport::nonFinite() const {
  std::size_t n = 0;
  for (const auto& p : passes) n += p.nonFinite;
  return n;
}

std::string ProbeReport::describe() const {
  std::string s = error;
  for (const auto& p : passes)
    if (p.nonFinite) s += (s.empty() ? "" : "; ") + p.pass + ": " + std::to_string(p.nonFinite);
  return s;
}

ProbeReport probeAllPasses(const bundle::Bundle& b, const render::Scene& scene, int width,
                           int height) {
  ProbeReport report;
  for (std::size_t i = 0; i < b.passes.size(); ++i) {
    PassProbe probe{b.passes[i].name, 0, !b.passes[i].colorTargets.empty()};
    if (probe.probed) {
      std::string error;
      auto renderer = render::Renderer::create(probeBundle(b, i), width, height, error);
      if (!renderer) {
        report.error = "probe of " + probe.pass + ": " + error;
        return report;
      }
      if (std::string e = renderer->render(scene); !e.empty()) {
        report.error = "probe of " + probe.pass + ": " + e;
        return report;
      }
      for (const auto& attachment : b.passes[i].colorTargets) {
        std::vector<std::uint8_t> rgba = renderer->readTarget(attachment.target).rgba;
        for (std::size_t p = 0; p < rgba.size(); p += 4) probe.nonFinite += rgba[p] > 127;
      }
    }
    report.passes.push_back(probe);
  }
  return report;
}

}  // namespace jcf::stability
