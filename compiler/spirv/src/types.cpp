#include "jcf/spirv/types.hpp"

#include <algorithm>

namespace jcf::spirv {

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Vertex:
      return "vertex";
    case Stage::Fragment:
      return "fragment";
  }
  return "unknown";
}

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out = d.file.empty() ? std::string("<unknown>") : d.file;
  if (d.line > 0) {
    out += ':' + std::to_string(d.line);
    if (d.column > 0) out += ':' + std::to_string(d.column);
  }
  out += d.severity == Severity::Error ? ": error: " : ": warning: ";
  out += d.message;
  return out;
}

std::string formatDiagnostics(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const Diagnostic& d : ds) {
    out += formatDiagnostic(d);
    out += '\n';
  }
  return out;
}

bool hasErrors(const std::vector<Diagnostic>& ds) {
  return std::any_of(ds.begin(), ds.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace jcf::spirv
