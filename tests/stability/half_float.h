#pragma once
// IEEE binary16 rounding in software, to emulate what a GPU computes in mediump. Every
// operation is done in float on binary16 values and rounded once to binary16: for + - * / and
// sqrt that is exactly the binary16 result (float's 24 bits >= 2 * 11 + 2, so the double
// rounding is harmless). Portable on purpose: clang 14 has no _Float16 on x86-64; where the
// compiler has it, the tests check this rounding against it.

#include <cmath>

namespace jcf::stability {

// ESSL only promises mediump magnitudes down to 2^-14: a GPU may flush binary16 subnormals.
enum class Subnormals { Keep, Flush };

float roundToHalf(float v, Subnormals mode);

// The mode Half arithmetic rounds with (tests switch it with SubnormalMode).
Subnormals& halfMode();

struct SubnormalMode {
  explicit SubnormalMode(Subnormals m) : previous(halfMode()) { halfMode() = m; }
  ~SubnormalMode() { halfMode() = previous; }
  SubnormalMode(const SubnormalMode&) = delete;
  SubnormalMode& operator=(const SubnormalMode&) = delete;
  Subnormals previous;
};

// A mediump float: holds a binary16 value, every result rounded to binary16.
struct Half {
  float v = 0;
  Half() = default;
  Half(float f) : v(roundToHalf(f, halfMode())) {}  // NOLINT: literals convert as in GLSL
  explicit operator float() const { return v; }
};

inline Half operator+(Half a, Half b) { return Half(a.v + b.v); }
inline Half operator-(Half a, Half b) { return Half(a.v - b.v); }
inline Half operator*(Half a, Half b) { return Half(a.v * b.v); }
inline Half operator/(Half a, Half b) { return Half(a.v / b.v); }
inline Half operator-(Half a) { return Half(-a.v); }
inline bool operator<(Half a, Half b) { return a.v < b.v; }
inline bool operator>(Half a, Half b) { return a.v > b.v; }

// Functions on both precisions, so one template can be instantiated for float and Half.
inline float toFloat(float v) { return v; }
inline float toFloat(Half h) { return h.v; }
inline float fmax(float a, float b) { return std::fmax(a, b); }
inline Half fmax(Half a, Half b) { return Half(std::fmax(a.v, b.v)); }
inline float fmin(float a, float b) { return std::fmin(a, b); }
inline Half fmin(Half a, Half b) { return Half(std::fmin(a.v, b.v)); }
inline float fsqrt(float v) { return std::sqrt(v); }
inline Half fsqrt(Half h) { return Half(std::sqrt(h.v)); }
inline float ffloor(float v) { return std::floor(v); }
inline Half ffloor(Half h) { return Half(std::floor(h.v)); }
inline float fclamp01(float v) { return std::fmin(std::fmax(v, 0.0f), 1.0f); }
inline Half fclamp01(Half h) { return Half(fclamp01(h.v)); }
// ESSL defines pow(x, y) as exp2(y * log2(x)): in mediump each of the three steps rounds.
inline float fpow(float x, float y) { return std::exp2(y * std::log2(x)); }
inline Half fpow(Half x, Half y) {
  Half l(std::log2(x.v));
  Half p = y * l;
  return Half(std::exp2(p.v));
}

}  // namespace jcf::stability
