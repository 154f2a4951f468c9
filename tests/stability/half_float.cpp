#include "half_float.h"

#include <cstdint>
#include <limits>

namespace jcf::stability {

float roundToHalf(float v, Subnormals mode) {
  if (std::isnan(v) || std::isinf(v) || v == 0) return v;
  const double a = std::fabs(static_cast<double>(v));
  int e = 0;
  std::frexp(a, &e);  // a = m * 2^e, m in [0.5, 1)
  // 11 significant bits for normals (exponent >= -14); a fixed 2^-24 quantum below.
  const int quantumExp = e - 1 >= -14 ? e - 1 - 10 : -24;
  const double q = std::ldexp(1.0, quantumExp);
  double r = std::nearbyint(a / q) * q;  // round half to even (the default rounding mode)
  if (r > 65504.0) r = std::numeric_limits<double>::infinity();
  if (mode == Subnormals::Flush && r < std::ldexp(1.0, -14)) r = 0;
  return static_cast<float>(v < 0 ? -r : r);
}

Subnormals& halfMode() {
  static Subnormals mode = Subnormals::Keep;
  return mode;
}

}  // namespace jcf::stability
