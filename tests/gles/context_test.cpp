#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <utility>
#include <vector>

#include "gles_fixture.h"
#include "under_asan.h"

namespace jcf::gles::test {
namespace {

TEST(HeadlessContextTest, CreatesAnEs3ContextWithoutWindow) {
  std::string error;
  std::optional<HeadlessContext> context = HeadlessContext::create(error);
  ASSERT_TRUE(context.has_value()) << error;
  std::cout << "GL_RENDERER: " << context->renderer() << "\nGL_VERSION: " << context->version()
            << "\nGLSL: " << context->shadingLanguageVersion()
            << "\nplatform: " << context->platform()
            << (context->usesPbuffer() ? " (pbuffer)" : " (no surface)") << "\n";
  EXPECT_EQ(context->version().rfind("OpenGL ES 3", 0), 0u) << context->version();
  if (context->renderer().find("llvmpipe") == std::string::npos) {
    std::cout << "note: renderer is not llvmpipe\n";
  }
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(eglGetCurrentContext(), context->context());
  // Extensions are listed and looked up exactly.
  EXPECT_FALSE(context->extensions().empty());
  EXPECT_TRUE(context->hasExtension(context->extensions().front()));
  EXPECT_FALSE(context->hasExtension("GL_JCF_no_such_extension"));
  EXPECT_FALSE(context->hasExtension(""));
}

TEST(HeadlessContextTest, MoveKeepsOneOwnerAndTeardownUnbinds) {
  std::string error;
  std::optional<HeadlessContext> first = HeadlessContext::create(error);
  ASSERT_TRUE(first.has_value()) << error;
  const EGLContext handle = first->context();
  HeadlessContext moved = std::move(*first);
  EXPECT_EQ(moved.context(), handle);
  EXPECT_EQ(first->context(), EGL_NO_CONTEXT);
  first.reset();  // the moved-from shell must not tear anything down
  EXPECT_EQ(eglGetCurrentContext(), handle);
  EXPECT_TRUE(checkGlError("after move").empty());
  { HeadlessContext sink = std::move(moved); }
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}

TEST(HeadlessContextTest, TwoContextsShareTheDisplay) {
  std::string error;
  std::optional<HeadlessContext> a = HeadlessContext::create(error);
  ASSERT_TRUE(a.has_value()) << error;
  std::optional<HeadlessContext> b = HeadlessContext::create(error);
  ASSERT_TRUE(b.has_value()) << error;
  EXPECT_NE(a->context(), b->context());
  b.reset();  // must not terminate the display under a
  ASSERT_TRUE(a->makeCurrent(error)) << error;
  EXPECT_NE(glGetString(GL_VERSION), nullptr);
}

TEST(HeadlessContextTest, ErrorNamesAreSpelledOut) {
  EXPECT_EQ(eglErrorName(EGL_BAD_DISPLAY), "EGL_BAD_DISPLAY");
  EXPECT_EQ(eglErrorName(EGL_NOT_INITIALIZED), "EGL_NOT_INITIALIZED");
  EXPECT_EQ(eglErrorName(0x1234), "EGL error 0x1234");
  EXPECT_EQ(glErrorName(GL_INVALID_OPERATION), "GL_INVALID_OPERATION");
  EXPECT_EQ(framebufferStatusName(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
            "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT");
}

TEST_F(GlesTest, CheckGlErrorReportsAndDrains) {
  EXPECT_TRUE(checkGlError("clean").empty());
  glEnable(0x1234);  // not a capability
  const std::string error = checkGlError("glEnable");
  EXPECT_EQ(error, "glEnable: GL_INVALID_ENUM (0x0500)");
  EXPECT_TRUE(checkGlError("drained").empty());
}

// The sanitizer run keeps GL test processes single-threaded (gles_environment.cpp says why):
// after a context has drawn and compiled a program, the only thread besides the main one may be
// Mesa's disk-cache queue, and only where a test asked for the shader cache. Only the
// AddressSanitizer build has this test: elsewhere Mesa keeps its threads.
#ifdef JCF_UNDER_ASAN
TEST_F(GlesTest, SanitizerRunsAreSingleThreaded) {
  program("#version 300 es\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n",
          "#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); "
          "}\n");
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const char* cacheSetting = std::getenv("MESA_SHADER_CACHE_DISABLE");
  const bool cacheOff = cacheSetting != nullptr && std::string(cacheSetting) == "true";
  std::vector<std::string> others;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) {
    if (entry.path().filename() == std::to_string(getpid())) continue;
    std::ifstream comm(entry.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (!cacheOff && name.find("disk$") != std::string::npos) continue;
    others.push_back(name);
  }
  EXPECT_TRUE(others.empty()) << "Mesa started " << others.size()
                              << " threads (first: " << (others.empty() ? "" : others.front())
                              << "); LP_NUM_THREADS=0 did not take effect";
}
#endif

}  // namespace
}  // namespace jcf::gles::test
