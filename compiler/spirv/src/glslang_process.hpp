// Once-per-process glslang::InitializeProcess()/FinalizeProcess().
#pragma once

namespace jcf::spirv::detail {

// Call before any glslang use. The first call initializes glslang; the
// matching FinalizeProcess runs at static destruction. Thread-safe.
void ensureGlslangInitialized();

}  // namespace jcf::spirv::detail
