#include "jcf/number_text.h"

#include <charconv>

namespace jcf {

std::string shortestNumber(double v) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

}  // namespace jcf
