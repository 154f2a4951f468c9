// The web build has no zlib: the page inflates .gz files with the browser's
// DecompressionStream('gzip') before the module sees them (app.js), so gzip data here is a bug
// of the caller, reported as an error instead of a failed inflate.
#include "text_util.hpp"

namespace jcf::molecule::detail {

std::string gunzip(std::string_view, std::size_t, std::string& out) {
  out.clear();
  return "gzip data reached the WebAssembly module, which has no zlib; the page decompresses "
         ".gz files before passing them (DecompressionStream)";
}

}  // namespace jcf::molecule::detail
