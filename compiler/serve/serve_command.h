#pragma once
// `jcfc serve`: a live preview. Compiles each CONFIG, serves the web page, the bundles and the
// molecules on 127.0.0.1, recompiles a CONFIG when it is saved and pushes the new bundle, its
// budget and the diagnostics to the page (docs/compiler.md "Live preview: jcfc serve").

#include <iosfwd>
#include <string>
#include <vector>

#include "session/compile_setup.h"

namespace jcf::serve {

struct ServeOptions {
  std::vector<std::string> configs;
  std::vector<std::string> molecules;
  int port = 8000;  // 0: any free port (printed)
  std::string profile = "mid-range";
  std::string webRoot;  // "" = build-web/web (compile_setup.h webRootPath())
  // --lan: bind `bindAddress` (or the machine's LAN address) and admit only requests that carry
  // a new random token; else 127.0.0.1 without one.
  bool lan = false;
  std::string bindAddress;
  std::string recordFile;  // --record: each device measurement appended as a JSON line
  int jobs = 0;
  session::CacheSettings cache;
};

// Runs until SIGINT or SIGTERM; 0 then, 1 when it cannot start, 2 on usage errors.
int runServe(const ServeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jcf::serve
