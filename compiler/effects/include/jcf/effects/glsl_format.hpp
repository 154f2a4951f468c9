// Float -> GLSL literal that reads back as the same float.
#pragma once

#include <string>

namespace jcf::effects {

// Shortest decimal that round-trips to |f| (std::to_chars), always with a '.'
// or exponent so GLSL parses it as float ("1.0", "0.25", "1e-05" -> "1e-05"
// keeps float type in GLSL ES 3.00 because of the exponent).
std::string glslFloat(float f);

}  // namespace jcf::effects
