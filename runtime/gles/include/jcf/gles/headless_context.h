#pragma once

#include <EGL/egl.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jcf::gles {

// "EGL_BAD_DISPLAY", ... ; unknown values as "EGL error 0x1234".
std::string eglErrorName(EGLint error);

// An OpenGL ES 3.x context made current on the creating thread, with no window.
//
// Display: EGL_PLATFORM_SURFACELESS_MESA through eglGetPlatformDisplayEXT when the client
// extensions offer it (Mesa, no X server or GPU needed), else eglGetDisplay(EGL_DEFAULT_DISPLAY)
// (what a device's EGL gives). Surface: none (EGL_KHR_surfaceless_context), else a 1x1 pbuffer.
// Render into a Framebuffer; the default framebuffer is not meant for drawing.
//
// EGL displays are per-process singletons: several HeadlessContexts on the same display share
// a reference count, and eglTerminate runs only when the last one is destroyed.
// The context is current on the thread that created it; makeCurrent() rebinds it (on this or
// another thread). Destroy it on a thread where it is current or on none.
class HeadlessContext {
 public:
  // Never aborts: on failure returns nullopt and sets `error` to a sentence naming the EGL call
  // and the EGL error code (e.g. "eglInitialize failed: EGL_NOT_INITIALIZED (0x3001)").
  static std::optional<HeadlessContext> create(std::string& error);

  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  HeadlessContext(HeadlessContext&& other) noexcept;
  HeadlessContext& operator=(HeadlessContext&& other) noexcept;
  ~HeadlessContext();

  // Makes this context current on the calling thread. False + `error` on failure.
  bool makeCurrent(std::string& error) const;

  // GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION as read at creation.
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }
  const std::string& shadingLanguageVersion() const { return glslVersion_; }
  // Whether the GL context lists this extension (glGetStringi(GL_EXTENSIONS, i)), exact match.
  bool hasExtension(std::string_view name) const;
  const std::vector<std::string>& extensions() const { return extensions_; }

  // How the context was obtained (for logs): "surfaceless" or "default display", and whether
  // a pbuffer surface backs it.
  const std::string& platform() const { return platform_; }
  bool usesPbuffer() const { return surface_ != EGL_NO_SURFACE; }

  EGLDisplay display() const { return display_; }
  EGLContext context() const { return context_; }

 private:
  HeadlessContext() = default;
  void release() noexcept;

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  std::string renderer_;
  std::string version_;
  std::string glslVersion_;
  std::string platform_;
  std::vector<std::string> extensions_;
};

}  // namespace jcf::gles
