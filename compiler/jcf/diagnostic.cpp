#include "jcf/diagnostic.h"

#include <algorithm>

namespace jcf {

bool Diagnostics::hasErrors() const { return count(Severity::Error) > 0; }

int Diagnostics::count(Severity s) const {
  return static_cast<int>(std::count_if(items_.begin(), items_.end(),
                                        [s](const Diagnostic& d) { return d.severity == s; }));
}

void Diagnostics::sortByPosition() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.file != b.file) return a.file < b.file;
    if (a.position.line != b.position.line) return a.position.line < b.position.line;
    return a.position.column < b.position.column;
  });
}

std::string formatText(const Diagnostic& d) {
  std::string where = d.file + ":" + std::to_string(d.position.line) + ":" +
                      std::to_string(d.position.column) + ": ";
  std::string out = where + (d.severity == Severity::Error ? "error: " : "warning: ");
  if (!d.pointer.empty()) out += d.pointer + ": ";
  out += d.message + "\n";
  if (!d.fix.empty()) out += where + "note: " + d.fix + "\n";
  return out;
}

std::string formatText(const Diagnostics& ds) {
  std::string out;
  for (const auto& d : ds.items()) out += formatText(d);
  return out;
}

}  // namespace jcf
