#pragma once
// Where Mesa's bifrost_compiler is, and which Mesa it was built from. The tool has no
// --version: the version is read from the source tree of the build it lies in
// (scripts/build-mesa-compilers puts it in $JCF_MESA_DIR/build, the source in .../src).

#include <string>
#include <vector>

namespace jcf::backend {

struct ToolLocation {
  std::string path;                 // an executable file; "" when none was found
  std::vector<std::string> looked;  // every place tried, in order (for "not found at ...")
  bool found() const { return !path.empty(); }
};

// `explicitPath` non-empty: only there. Else $JCF_MESA_DIR/bin/bifrost_compiler,
// $XDG_CACHE_HOME/jcf-mesa/bin/..., ~/.cache/jcf-mesa/bin/..., then each directory of $PATH.
ToolLocation locateBifrostCompiler(const std::string& explicitPath);

// "22.3.6" from the VERSION file of the Mesa source tree the tool was built from (the build's
// meson-info, else a VERSION beside a meson.build in an enclosing directory or its src/), or
// "unknown".
std::string mesaVersionOf(const std::string& toolPath);

}  // namespace jcf::backend
