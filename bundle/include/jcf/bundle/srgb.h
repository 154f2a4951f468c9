#pragma once
// The sRGB transfer function (IEC 61966-2-1), exact: the bundle holds colours linear (camera
// background, baked albedo and light colours), RGBA8 targets hold them display-encoded, and
// the shaders' linearToSrgb / srgbToLinear (shader_src/README.md "Colours") are these formulas.
// Shared by the compiler (decoding JCF bytes), the runtime (encoding the clear colour) and the
// CPU references (in double), so all three agree on every level.

#include <algorithm>
#include <cmath>

namespace jcf::bundle {

// Display value in [0, 1] (byte / 255) -> linear.
template <class T>
T srgbToLinear(T display) {
  return display <= T(0.04045) ? display / T(12.92)
                               : std::pow((display + T(0.055)) / T(1.055), T(2.4));
}

// Linear -> display value in [0, 1], clamped as an RGBA8 target clamps.
template <class T>
T linearToSrgb(T linear) {
  T c = std::clamp(linear, T(0), T(1));
  return c < T(0.0031308) ? c * T(12.92) : T(1.055) * std::pow(c, T(1) / T(2.4)) - T(0.055);
}

}  // namespace jcf::bundle
