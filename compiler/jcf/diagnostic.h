#pragma once
// A diagnostic says where (file:line:column and JSON pointer), what is wrong and how to fix it.
// Every stage of jcfc collects them into a Diagnostics list instead of stopping at the first.

#include <string>
#include <string_view>
#include <vector>

namespace jcf {

enum class Severity { Warning, Error };

struct SourcePosition {
  int line = 1;    // 1-based
  int column = 1;  // 1-based, counted in Unicode code points
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;
  SourcePosition position;
  std::string pointer;  // RFC 6901 JSON pointer of the offending value ("" = whole document)
  std::string message;  // what is wrong
  std::string fix;      // how to fix it (may be empty)
};

class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  const std::vector<Diagnostic>& items() const { return items_; }
  bool hasErrors() const;
  int count(Severity s) const;
  // Orders by position so that output reads top to bottom like the file (stable for ties).
  void sortByPosition();

 private:
  std::vector<Diagnostic> items_;
};

// Editor-friendly text: "file:line:col: error: /pointer: message" plus a "note: fix" line.
// `text` with control bytes (terminal escapes among them) as \xNN; UTF-8 stays as it is.
std::string printable(std::string_view text);

std::string formatText(const Diagnostic& d);
std::string formatText(const Diagnostics& ds);

}  // namespace jcf
