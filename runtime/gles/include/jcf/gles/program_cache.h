#pragma once
// A disk cache of linked program binaries (glGetProgramBinary / glProgramBinary, core in
// OpenGL ES 3.0) so that an app's second start links its programs without compiling them.
//
// Entries are keyed by the driver (GL_VENDOR, GL_RENDERER, GL_VERSION) and both sources, so a
// driver update or a new bundle never loads a stale binary. A binary the driver refuses
// (glProgramBinary leaves GL_LINK_STATUS false, which the spec allows at any time) falls back to
// compiling from source and replaces the entry. Where the driver offers no binary format
// (GL_NUM_PROGRAM_BINARY_FORMATS == 0) the cache only compiles. Files are written atomically
// (temporary file + rename); a truncated or foreign file is ignored, never trusted.

#include <GLES3/gl3.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "jcf/gles/program_builder.h"

namespace jcf::gles {

struct ProgramCacheStats {
  int loaded = 0;    // programs linked from a cached binary
  int compiled = 0;  // programs compiled from source (no entry, or the entry was refused)
  int refused = 0;   // entries present but unusable (corrupt, foreign, driver refused them)
  int stored = 0;    // binaries written
  std::string lastWriteError;  // why the last store failed ("" if none did)
};

class ProgramBinaryCache {
 public:
  // `directory` is created on the first store. Needs a current context (reads the driver's
  // identity and binary formats).
  explicit ProgramBinaryCache(std::string directory);

  // Like buildProgram, but served from the cache when it holds a binary for these sources.
  ProgramBuild build(std::string_view vertexSource, std::string_view fragmentSource);

  bool driverOffersBinaries() const { return binaryFormats_ > 0; }
  const ProgramCacheStats& stats() const { return stats_; }
  const std::string& directory() const { return directory_; }
  // The file an entry for these sources lives in (for tests and tools).
  std::string entryPath(std::string_view vertexSource, std::string_view fragmentSource) const;

 private:
  std::string directory_;
  std::string driverIdentity_;
  GLint binaryFormats_ = 0;
  ProgramCacheStats stats_;
};

}  // namespace jcf::gles
