// The web build's CML reader: a refusal. pugixml, which read_cml.cpp parses the XML with, exists
// here only as a host library (Debian ships no source, emscripten's port needs a network).
#include "text_util.hpp"

namespace jcf::molecule::detail {

ReadResult readCml(std::string_view, const std::string& file) {
  ReadResult result;
  result.error = file +
                 ": CML is not read in the browser build (it has no XML parser); convert it to "
                 "MOL/SDF, e.g. `obabel " +
                 file + " -O molecule.sdf`, or use jcf-render";
  return result;
}

}  // namespace jcf::molecule::detail
