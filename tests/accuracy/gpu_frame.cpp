#include "gpu_frame.h"

#include <cmath>

#include "jcf/render/renderer.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"

namespace jcf::accuracy {

GpuFrame renderJcf(const std::string& jcfText, const render::Scene& scene, int width, int height) {
  GpuFrame frame;
  frame.width = width;
  frame.height = height;
  LoadResult loaded = loadConfigText(jcfText, "accuracy.json");
  if (!loaded.config) {
    frame.error = "invalid JCF: " + formatText(loaded.diagnostics);
    return frame;
  }
  frame.config = *loaded.config;
  pipeline::CompileOutput out = pipeline::compileConfig(frame.config, jcfText, "accuracy.json");
  if (!out.ok()) {
    frame.error = "jcfc: " + spirv::formatDiagnostics(out.diagnostics);
    return frame;
  }
  frame.bundle = out.bundle;
  auto renderer = render::Renderer::create(frame.bundle, width, height, frame.error);
  if (!renderer) return frame;
  frame.error = renderer->render(scene);
  if (frame.error.empty()) frame.rgba = renderer->readOutput();
  return frame;
}

std::string oneShaderJcf(const std::string& shader, const std::string& lights, bool orthographic) {
  return std::string(R"({"camera": {"orthographic": )") + (orthographic ? "true" : "false") +
         R"(, "bgcolor": [30, 40, 50], "fov": 40}, "mapping": {"atom": "s", "connector": "s",)" +
         R"( "post_effects": []}, "shaders": [{"name": "s", )" + shader + R"(}], "lights": )" +
         lights + "}";
}

render::Scene smallScene(bool withConnector) {
  render::Scene s;
  const std::array<std::uint8_t, 4> red{230, 60, 50, 255}, blue{60, 90, 220, 255},
      white{250, 250, 250, 255}, grey{144, 144, 144, 255};
  s.atoms.push_back({-1.6f, 0.0f, 0.0f, 0.9f, red});
  s.atoms.push_back({1.4f, 0.3f, -0.5f, 1.1f, blue});
  s.atoms.push_back({0.0f, 1.6f, 0.6f, 0.6f, white});
  s.atoms.push_back({0.3f, -1.2f, 0.9f, 0.7f, grey});  // partly in front of the blue one
  if (withConnector) s.connectors.push_back({-1.6f, 0, 0, 0.3f, 1.4f, 0.3f, -0.5f, red, blue});
  s.radius = 2.65f;
  return s;
}

}  // namespace jcf::accuracy
