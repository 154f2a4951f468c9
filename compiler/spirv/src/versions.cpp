#include "jcf/spirv/versions.hpp"

#include <glslang/build_info.h>
#include <spirv-tools/libspirv.h>

namespace jcf::spirv {

std::string libraryVersions() {
  return "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." +
         std::to_string(GLSLANG_VERSION_MINOR) + "." + std::to_string(GLSLANG_VERSION_PATCH) +
         GLSLANG_VERSION_FLAVOR + ", " + spvSoftwareVersionDetailsString();
}

}  // namespace jcf::spirv
