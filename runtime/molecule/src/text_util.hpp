// Internal helpers of the readers: line splitting, strict number parsing, error messages.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "jcf/molecule/molecule.hpp"

namespace jcf::molecule::detail {

// Lines without their terminator ("\n", "\r\n" or a lone "\r" at the end). Proportional to the
// text, never to a count read from it.
inline std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isSpace(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !isSpace(s[j])) ++j;
    if (j > i) words.push_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

// Columns [first, first + count) of a line, 0-based, clipped to the line.
inline std::string_view columns(std::string_view line, std::size_t first, std::size_t count) {
  if (first >= line.size()) return {};
  return line.substr(first, count);
}

// The whole (trimmed) field must be a finite decimal number.
inline bool parseFloat(std::string_view s, float& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(value)) return false;
  if (std::fabs(value) > 1.0e30) return false;  // keeps every later distance finite in float
  out = static_cast<float>(value);
  return true;
}

// The whole (trimmed) field must be a non-negative decimal integer (no sign but '+').
inline bool parseUnsigned(std::string_view s, std::uint64_t& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

inline bool parseSigned(std::string_view s, std::int64_t& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// A field quoted for an error message: at most 24 bytes, non-printable bytes as '?'.
inline std::string quote(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 24; ++i) {
    const char c = s[i];
    out += (c >= 32 && c < 127) ? c : '?';
  }
  if (s.size() > 24) out += "...";
  return out + "'";
}

inline ReadResult fail(const std::string& file, std::size_t line, const std::string& what) {
  ReadResult result;
  result.error = file + ":" + std::to_string(line) + ": " + what;
  return result;
}

// The file name without directories and extension(s), for molecules without a name.
std::string stemOf(const std::string& path);

// Element from a symbol in a file: a table symbol or a dummy symbol (-> 0). False if neither.
bool resolveElement(std::string_view symbol, std::uint8_t& z);

// perceiveBonds for a reader: the perceived bonds, its doubts appended to `warnings` as
// "file: ...", or false with `error` set when perception refused the atoms.
bool perceiveForFile(const std::vector<Atom>& atoms, const std::string& file,
                     std::vector<Bond>& bonds, std::vector<std::string>& warnings,
                     std::string& error);

// Bonds to (a < b), sorted, duplicates merged (the highest order wins).
void normalizeBonds(std::vector<Bond>& bonds);

// True when the data starts with the gzip magic bytes. Inline, not in gunzip.cpp: the web build
// has no zlib (runtime/web/no_gunzip.cpp) and still tells gzip data apart.
inline bool isGzip(std::string_view data) {
  return data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f &&
         static_cast<unsigned char>(data[1]) == 0x8b;
}

// Inflates gzip data (one or more members) into out; at most limit bytes. Returns "" or what is
// wrong ("gzip data is corrupt ...; ..."), and then out is empty.
std::string gunzip(std::string_view data, std::size_t limit, std::string& out);

ReadResult readXyz(std::string_view text, const std::string& file);
ReadResult readMol(std::string_view text, const std::string& file);
ReadResult readPdb(std::string_view text, const std::string& file, const ReadOptions& options);
ReadResult readMmcif(std::string_view text, const std::string& file, const ReadOptions& options);
ReadResult readCml(std::string_view text, const std::string& file);
// The compact form (read_compact.cpp): its bonds are taken as they are, never perceived again.
ReadResult readCompact(std::string_view data, const std::string& file);

}  // namespace jcf::molecule::detail
