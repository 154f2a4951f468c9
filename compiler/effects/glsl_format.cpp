#include "jcf/effects/glsl_format.hpp"

#include <array>
#include <charconv>

namespace jcf::effects {

std::string glslFloat(float f) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), f);
  std::string s(buf.data(), res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // "n": nan/inf never expected
  return s;
}

}  // namespace jcf::effects
