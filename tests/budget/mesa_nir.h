#pragma once
// A minimal headless GLES context (EGL_PLATFORM_SURFACELESS_MESA) and Mesa's own NIR dump of a
// linked program (MESA_GLSL=dump), for the independent cross-check of the cost model.

#include <map>
#include <string>
#include <vector>

namespace jcf::budget::testing {

struct NirCounts {
  double alu = 0;      // arithmetic ALU ops per component (moves, vecN, constants excluded)
  double texture = 0;  // tex, txb, txl, txd, txf, txf_ms, tg4
  std::map<std::string, double> ops;  // per opcode
  bool found = false;                 // a fragment NIR dump was found
};

class MesaContext {
 public:
  MesaContext();  // sets MESA_GLSL=dump before creating the context
  ~MesaContext();
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::string renderer() const;

  // Links vs+fs with stdout/stderr captured; returns the captured text, link log in |log|.
  std::string linkAndCapture(const std::string& vs, const std::string& fs, bool& linked,
                             std::string& log);

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string error_;
};

// Parses the last "shader: MESA_SHADER_FRAGMENT" NIR block of a MESA_GLSL=dump capture.
NirCounts parseFragmentNir(const std::string& dump);

}  // namespace jcf::budget::testing
