#include "glslang_process.hpp"

#include <glslang/Public/ShaderLang.h>

namespace jcf::spirv::detail {
namespace {

struct GlslangProcess {
  GlslangProcess() { glslang::InitializeProcess(); }
  ~GlslangProcess() { glslang::FinalizeProcess(); }
  GlslangProcess(const GlslangProcess&) = delete;
  GlslangProcess& operator=(const GlslangProcess&) = delete;
};

}  // namespace

void ensureGlslangInitialized() {
  // Function-local static: initialized exactly once, thread-safe (C++11).
  static const GlslangProcess process;
  (void)process;
}

}  // namespace jcf::spirv::detail
