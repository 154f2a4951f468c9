#include "jcf/diagnostic.h"

#include <algorithm>
#include <cstdio>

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

std::string printable(std::string_view text) {
  std::string out;
  for (char c : text) {
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

// Keys, values and file names come from the user: escaped, so that a JCF cannot send
// terminal escape sequences through jcfc's messages.
std::string formatText(const Diagnostic& d) {
  std::string where = printable(d.file) + ":" + std::to_string(d.position.line) + ":" +
                      std::to_string(d.position.column) + ": ";
  std::string out = where + (d.severity == Severity::Error ? "error: " : "warning: ");
  if (!d.pointer.empty()) out += printable(d.pointer) + ": ";
  out += printable(d.message) + "\n";
  if (!d.fix.empty()) out += where + "note: " + printable(d.fix) + "\n";
  return out;
}

std::string formatText(const Diagnostics& ds) {
  std::string out;
  for (const auto& d : ds.items()) out += formatText(d);
  return out;
}

}  // namespace jcf
