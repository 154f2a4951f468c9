#include "webgl_context.h"

#include <GLES3/gl3.h>

namespace jcf::web {
namespace {

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

}  // namespace

std::optional<WebGlContext> WebGlContext::create(const std::string& canvasSelector,
                                                 std::string& error) {
  EmscriptenWebGLContextAttributes attributes;
  emscripten_webgl_init_context_attributes(&attributes);
  attributes.majorVersion = 2;  // WebGL 2 = OpenGL ES 3.0, what the bundles are proven to run on
  attributes.minorVersion = 0;
  // The default framebuffer is never drawn into: no depth, stencil or multisampling there.
  attributes.depth = EM_FALSE;
  attributes.stencil = EM_FALSE;
  attributes.antialias = EM_FALSE;
  const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle =
      emscripten_webgl_create_context(canvasSelector.c_str(), &attributes);
  if (handle <= 0) {
    error = "cannot create a WebGL 2 context on " + canvasSelector + " (emscripten error " +
            std::to_string(handle) + "); this browser may have WebGL 2 disabled";
    return std::nullopt;
  }
  if (const EMSCRIPTEN_RESULT r = emscripten_webgl_make_context_current(handle);
      r != EMSCRIPTEN_RESULT_SUCCESS) {
    emscripten_webgl_destroy_context(handle);
    error = "cannot make the WebGL 2 context current (emscripten error " + std::to_string(r) + ")";
    return std::nullopt;
  }
  return WebGlContext(handle);
}

// The page has one context, but a query must not read another one that happens to be current.
std::string WebGlContext::renderer() const {
  emscripten_webgl_make_context_current(handle_);
  return glString(GL_RENDERER);
}

std::string WebGlContext::version() const {
  emscripten_webgl_make_context_current(handle_);
  return glString(GL_VERSION);
}

}  // namespace jcf::web
