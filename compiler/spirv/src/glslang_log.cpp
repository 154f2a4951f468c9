#include "glslang_log.hpp"

#include <cctype>
#include <string>

namespace jcf::spirv::detail {
namespace {

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool isSummaryLine(std::string_view rest) {
  return rest.find("compilation errors.") != std::string_view::npos ||
         rest.find("compilation warnings.") != std::string_view::npos;
}

// Finds the first ":<digits>: " in |rest|; returns its position or npos.
size_t findLineMarker(std::string_view rest, int& line, size_t& messageStart) {
  for (size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] != ':') continue;
    size_t j = i + 1;
    int value = 0;
    while (j < rest.size() && std::isdigit(static_cast<unsigned char>(rest[j])) != 0) {
      if (value < 100000000) value = value * 10 + (rest[j] - '0');
      ++j;
    }
    if (j > i + 1 && j < rest.size() && rest[j] == ':') {
      line = value;
      messageStart = j + 1;
      while (messageStart < rest.size() && rest[messageStart] == ' ') ++messageStart;
      return i;
    }
  }
  return std::string_view::npos;
}

}  // namespace

void parseGlslangLog(std::string_view log, std::string_view fileName,
                     std::vector<Diagnostic>& out) {
  std::vector<Diagnostic> located;
  std::vector<Diagnostic> unlocated;
  while (!log.empty()) {
    size_t eol = log.find('\n');
    std::string_view lineText = log.substr(0, eol);
    log = eol == std::string_view::npos ? std::string_view{} : log.substr(eol + 1);
    if (!lineText.empty() && lineText.back() == '\r') lineText.remove_suffix(1);
    if (lineText.empty()) continue;

    Diagnostic d;
    d.file = std::string(fileName);
    std::string_view rest;
    if (startsWith(lineText, "ERROR: ")) {
      rest = lineText.substr(7);
    } else if (startsWith(lineText, "INTERNAL ERROR: ")) {
      rest = lineText.substr(16);
    } else if (startsWith(lineText, "UNIMPLEMENTED: ")) {
      rest = lineText.substr(15);
    } else if (startsWith(lineText, "WARNING: ")) {
      d.severity = Severity::Warning;
      rest = lineText.substr(9);
    } else if (startsWith(lineText, "NOTE: ")) {
      continue;
    } else {
      // Continuation or free text (e.g. link messages): keep as unlocated.
      rest = lineText;
    }
    int line = 0;
    size_t messageStart = 0;
    if (findLineMarker(rest, line, messageStart) != std::string_view::npos) {
      d.line = line;
      d.message = std::string(rest.substr(messageStart));
      located.push_back(std::move(d));
    } else if (!isSummaryLine(rest)) {
      d.message = std::string(rest);
      unlocated.push_back(std::move(d));
    }
  }
  const bool locatedError = hasErrors(located);
  for (Diagnostic& d : located) out.push_back(std::move(d));
  for (Diagnostic& d : unlocated) {
    // A bare "ERROR:" line adds nothing once a located error explains it.
    if (locatedError && d.severity == Severity::Error && d.message.empty()) continue;
    out.push_back(std::move(d));
  }
}

}  // namespace jcf::spirv::detail
