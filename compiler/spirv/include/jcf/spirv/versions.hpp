#pragma once
// The shader libraries this stage was built with, for `jcfc --version` and the variant cache's
// compiler identity.

#include <string>

namespace jcf::spirv {

// e.g. "glslang 12.0.0, SPIRV-Tools v2022.4 (SPIRV-Tools v2022.4-...)".
std::string libraryVersions();

}  // namespace jcf::spirv
