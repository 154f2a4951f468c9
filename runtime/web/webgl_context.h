#pragma once
// The browser's counterpart of gles::HeadlessContext: a WebGL 2 context (OpenGL ES 3.0 to the
// C++ code) on a page's canvas, made current. The renderer draws into its own framebuffers, so
// the canvas only has to exist; nothing is drawn into its default framebuffer.

#include <emscripten/html5.h>

#include <optional>
#include <string>

namespace jcf::web {

class WebGlContext {
 public:
  // `canvasSelector` is a CSS selector ("#jcf-gl"). Never aborts: on failure returns nullopt and
  // sets `error` (no WebGL 2 in this browser, no such canvas).
  static std::optional<WebGlContext> create(const std::string& canvasSelector, std::string& error);
  // GL_RENDERER and GL_VERSION, e.g. "ANGLE (Google, Vulkan 1.3.0 (SwiftShader ...))".
  std::string renderer() const;
  std::string version() const;

 private:
  explicit WebGlContext(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle) : handle_(handle) {}
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle_ = 0;
};

}  // namespace jcf::web
