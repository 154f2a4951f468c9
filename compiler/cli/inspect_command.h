#pragma once

#include <iosfwd>
#include <string>

namespace jcf::cli {

struct InspectOptions {
  std::string bundle;
  bool json = false;
  std::string sourceOf;  // --source PROGRAM: print that program's GLSL ES only
};

// Like Filament's matinfo: what a bundle holds. Returns the exit status.
int runInspect(const InspectOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jcf::cli
