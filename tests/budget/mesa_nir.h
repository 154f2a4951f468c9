#pragma once
// A minimal headless GLES context (EGL_PLATFORM_SURFACELESS_MESA) and Mesa's own NIR dump of a
// linked program (MESA_GLSL=dump), for the independent cross-check of the cost model.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "jcf/gles/headless_context.h"

namespace jcf::budget::testing {

struct NirCounts {
  double alu = 0;      // arithmetic ALU ops per component (moves, vecN, constants excluded)
  double texture = 0;  // tex, txb, txl, txd, txf, txf_ms, tg4
  std::map<std::string, double> ops;  // per opcode
  bool found = false;                 // a fragment NIR dump was found
};

// The project's one headless context (jcf::gles::HeadlessContext), created with Mesa's NIR dump
// on. Its display is shared with the one tests/gles/gles_environment.cpp keeps initialized for
// the whole process, so destroying this context never unloads the driver (see there for what
// an unload mid-process leaks on an AMD CPU).
class MesaContext {
 public:
  MesaContext();  // sets MESA_GLSL=dump before creating the context
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::string renderer() const;

  // Links vs+fs with stdout/stderr captured; returns the captured text, link log in |log|.
  std::string linkAndCapture(const std::string& vs, const std::string& fs, bool& linked,
                             std::string& log);

 private:
  std::optional<gles::HeadlessContext> context_;
  std::string error_;
};

// Parses the last "shader: MESA_SHADER_FRAGMENT" NIR block of a MESA_GLSL=dump capture.
NirCounts parseFragmentNir(const std::string& dump);

}  // namespace jcf::budget::testing
