#pragma once
// Force-included in the web build only (CMakeLists.txt): emscripten 3.1.6 ships libc++ 13, which
// lacks C++20 pieces the shared sources use and libc++ 14+ has. Each is the standard's own
// definition on a compiler builtin, and is skipped once the library has it.
#include <bit>
#include <version>

#if !defined(__cpp_lib_bit_cast)
namespace std {
template <class To, class From>
constexpr To bit_cast(const From& from) noexcept {
  return __builtin_bit_cast(To, from);
}
}  // namespace std
#endif

#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 17000
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <string>

namespace std {
// std::from_chars for double (libc++ 17+), chars_format::general only: no leading whitespace,
// '+' or hex, which strtod would take; strtod converts (emscripten has only the C locale).
inline from_chars_result from_chars(const char* first, const char* last, double& value,
                                    chars_format = chars_format::general) {
  const char* p = first;
  if (p != last && *p == '-') ++p;
  if (p == last || std::isspace(static_cast<unsigned char>(*p)) || *p == '+' || *p == '-')
    return {first, errc::invalid_argument};
  if (last - p >= 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    value = first == p ? 0.0 : -0.0;  // from_chars reads the "0" and stops at the 'x'
    return {p + 1, errc{}};
  }
  const std::string text(first, last);
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {first, errc::invalid_argument};
  const char* stop = first + (end - text.c_str());
  if (errno == ERANGE) return {stop, errc::result_out_of_range};  // value left unchanged
  value = parsed;
  return {stop, errc{}};
}
}  // namespace std
#endif
