#include "gpu_frame.h"

#include <cmath>

#include "jcf/reference/small_scene.h"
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

render::Scene smallScene(bool withConnector) { return reference::smallScene(withConnector); }

}  // namespace jcf::accuracy
