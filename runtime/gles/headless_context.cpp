#include "jcf/gles/headless_context.h"

#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include <utility>

namespace jcf::gles {
namespace {

// eglInitialize/eglTerminate are per display, not per caller: count our users of each display.
std::mutex& displayMutex() {
  static std::mutex mutex;
  return mutex;
}
std::map<EGLDisplay, int>& displayRefs() {
  static std::map<EGLDisplay, int> refs;
  return refs;
}

std::string eglFailure(const char* call) {
  const EGLint code = eglGetError();
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(code));
  return std::string(call) + " failed: " + eglErrorName(code) + " (" + hex + ")";
}

bool hasWord(const char* list, std::string_view word) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const auto end = rest.find(' ');
    if (rest.substr(0, end) == word) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

std::string glString(GLenum name) {
  const GLubyte* value = glGetString(name);
  return value != nullptr ? reinterpret_cast<const char*>(value) : "";
}

}  // namespace

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default: {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "EGL error 0x%04X", static_cast<unsigned>(error));
      return buffer;
    }
  }
}

std::optional<HeadlessContext> HeadlessContext::create(std::string& error) {
  HeadlessContext ctx;

  // 1. Display: Mesa's surfaceless platform when offered, else the default display.
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (clientExtensions == nullptr) eglGetError();  // EGL 1.4 without client extensions
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string surfacelessNote;
  if (hasWord(clientExtensions, "EGL_MESA_platform_surfaceless") &&
      hasWord(clientExtensions, "EGL_EXT_platform_base")) {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay != nullptr) {
      display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display == EGL_NO_DISPLAY) {
        surfacelessNote = "; surfaceless: " + eglFailure("eglGetPlatformDisplayEXT");
      } else {
        ctx.platform_ = "surfaceless";
      }
    }
  }
  if (display == EGL_NO_DISPLAY) {
    display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY) {
      error = eglFailure("eglGetDisplay(EGL_DEFAULT_DISPLAY)") + surfacelessNote;
      return std::nullopt;
    }
    ctx.platform_ = "default display";
  }

  // 2. Initialize (once per display for this process).
  {
    std::lock_guard lock(displayMutex());
    int& refs = displayRefs()[display];
    if (refs == 0) {
      EGLint major = 0;
      EGLint minor = 0;
      if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        error = eglFailure("eglInitialize") + " on the " + ctx.platform_ + surfacelessNote;
        displayRefs().erase(display);
        return std::nullopt;
      }
    }
    ++refs;
    ctx.display_ = display;  // from here on release() balances the reference
  }

  const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
  const char* eglVersion = eglQueryString(display, EGL_VERSION);
  const bool egl15 = eglVersion != nullptr && std::string_view(eglVersion) >= "1.5";
  const bool surfaceless = hasWord(displayExtensions, "EGL_KHR_surfaceless_context");
  const bool createContextExt = egl15 || hasWord(displayExtensions, "EGL_KHR_create_context");

  // 3. ES API and a config that can make ES 3 contexts (and pbuffers if needed).
  if (eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) {
    error = eglFailure("eglBindAPI(EGL_OPENGL_ES_API)");
    return std::nullopt;
  }
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_ES3_BIT,
                                  EGL_SURFACE_TYPE,
                                  surfaceless ? 0 : EGL_PBUFFER_BIT,
                                  EGL_RED_SIZE,
                                  8,
                                  EGL_GREEN_SIZE,
                                  8,
                                  EGL_BLUE_SIZE,
                                  8,
                                  EGL_ALPHA_SIZE,
                                  8,
                                  EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  if (eglChooseConfig(display, configAttribs, &config, 1, &configCount) != EGL_TRUE) {
    error = eglFailure("eglChooseConfig");
    return std::nullopt;
  }
  if (configCount < 1) {
    error = std::string("eglChooseConfig found no RGBA8 config with EGL_OPENGL_ES3_BIT") +
            (surfaceless ? "" : " and EGL_PBUFFER_BIT");
    return std::nullopt;
  }

  // 4. ES 3.0 context (the driver may give a later compatible version, e.g. 3.2).
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                   EGL_NONE};
  const EGLint contextAttribsEgl14[] = {EGL_CONTEXT_CLIENT_VERSION, 3, EGL_NONE};
  ctx.context_ = eglCreateContext(display, config, EGL_NO_CONTEXT,
                                  createContextExt ? contextAttribs : contextAttribsEgl14);
  if (ctx.context_ == EGL_NO_CONTEXT) {
    error = eglFailure("eglCreateContext(OpenGL ES 3.0)");
    return std::nullopt;
  }

  // 5. Current without a surface, else with a 1x1 pbuffer.
  if (!surfaceless) {
    const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    ctx.surface_ = eglCreatePbufferSurface(display, config, pbufferAttribs);
    if (ctx.surface_ == EGL_NO_SURFACE) {
      error = eglFailure("eglCreatePbufferSurface(1x1)") +
              " (the display has no EGL_KHR_surfaceless_context)";
      return std::nullopt;
    }
  }
  if (std::string makeCurrentError; !ctx.makeCurrent(makeCurrentError)) {
    error = makeCurrentError;
    return std::nullopt;
  }

  ctx.renderer_ = glString(GL_RENDERER);
  ctx.version_ = glString(GL_VERSION);
  ctx.glslVersion_ = glString(GL_SHADING_LANGUAGE_VERSION);
  GLint extensionCount = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensionCount);
  for (GLint i = 0; i < extensionCount; ++i) {
    const GLubyte* name = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (name != nullptr) ctx.extensions_.emplace_back(reinterpret_cast<const char*>(name));
  }
  if (ctx.version_.rfind("OpenGL ES 3", 0) != 0) {
    error = "context is not OpenGL ES 3.x: GL_VERSION = \"" + ctx.version_ + "\"";
    return std::nullopt;
  }
  return ctx;
}

bool HeadlessContext::makeCurrent(std::string& error) const {
  if (eglMakeCurrent(display_, surface_, surface_, context_) != EGL_TRUE) {
    error = eglFailure(surface_ == EGL_NO_SURFACE ? "eglMakeCurrent(EGL_NO_SURFACE)"
                                                  : "eglMakeCurrent(pbuffer)");
    return false;
  }
  return true;
}

bool HeadlessContext::hasExtension(std::string_view name) const {
  return std::find(extensions_.begin(), extensions_.end(), name) != extensions_.end();
}

HeadlessContext::HeadlessContext(HeadlessContext&& other) noexcept
    : display_(std::exchange(other.display_, EGL_NO_DISPLAY)),
      context_(std::exchange(other.context_, EGL_NO_CONTEXT)),
      surface_(std::exchange(other.surface_, EGL_NO_SURFACE)),
      renderer_(std::move(other.renderer_)),
      version_(std::move(other.version_)),
      glslVersion_(std::move(other.glslVersion_)),
      platform_(std::move(other.platform_)),
      extensions_(std::move(other.extensions_)) {}

HeadlessContext& HeadlessContext::operator=(HeadlessContext&& other) noexcept {
  if (this != &other) {
    release();
    display_ = std::exchange(other.display_, EGL_NO_DISPLAY);
    context_ = std::exchange(other.context_, EGL_NO_CONTEXT);
    surface_ = std::exchange(other.surface_, EGL_NO_SURFACE);
    renderer_ = std::move(other.renderer_);
    version_ = std::move(other.version_);
    glslVersion_ = std::move(other.glslVersion_);
    platform_ = std::move(other.platform_);
    extensions_ = std::move(other.extensions_);
  }
  return *this;
}

HeadlessContext::~HeadlessContext() { release(); }

void HeadlessContext::release() noexcept {
  if (display_ == EGL_NO_DISPLAY) return;
  if (context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  {
    std::lock_guard lock(displayMutex());
    auto it = displayRefs().find(display_);
    if (it != displayRefs().end() && --it->second == 0) {
      displayRefs().erase(it);
      eglTerminate(display_);
      eglReleaseThread();
    }
  }
  display_ = EGL_NO_DISPLAY;
  context_ = EGL_NO_CONTEXT;
  surface_ = EGL_NO_SURFACE;
}

}  // namespace jcf::gles
