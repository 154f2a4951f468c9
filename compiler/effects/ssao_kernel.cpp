#include "jcf/effects/ssao_kernel.hpp"

#include <cmath>

#include "jcf/effects/glsl_format.hpp"
#include "jcf/effects/prng.hpp"

namespace jcf::effects {
namespace {

// Van der Corput radical inverse in base 2 of i (exact in double for i < 2^32).
double radicalInverse2(uint32_t i) {
  double out = 0.0, place = 0.5;
  for (; i != 0; i >>= 1, place *= 0.5)
    if (i & 1u) out += place;
  return out;
}

}  // namespace

std::vector<Vec3f> ssaoKernel(uint32_t count, uint64_t seed) {
  std::vector<Vec3f> out;
  out.reserve(count);
  Pcg32 rng(seed);
  // The spiral's starting angle: the only thing the seed picks.
  const double phase = rng.nextFloat01() * 6.283185307179586;
  const double goldenAngle = 2.399963229728653;  // pi (3 - sqrt 5)
  for (uint32_t i = 0; i < count; ++i) {
    // Cosine-weighted directions about +z, stratified: equal-area rings of the unit disc
    // (u = r^2) on a golden-angle spiral, lifted onto the hemisphere (Malley's method).
    const double u = (i + 0.5) / count;
    const double r = std::sqrt(u);
    const double z = std::sqrt(1.0 - u);
    const double phi = phase + goldenAngle * i;
    // Lengths lerp(0.2, 1, s) with s stratified in [0, 1) and decorrelated from the ring
    // (the radical inverse of i).
    const double s = radicalInverse2(i) + 0.5 / count;
    const double len = 0.2 + 0.8 * (s < 1.0 ? s : s - 1.0);
    out.push_back({static_cast<float>(r * std::cos(phi) * len),
                   static_cast<float>(r * std::sin(phi) * len), static_cast<float>(z * len)});
  }
  return out;
}

std::string glslVec3List(const std::vector<Vec3f>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i != 0) s += ',';
    s += "vec3(" + glslFloat(v[i].x) + "," + glslFloat(v[i].y) + "," + glslFloat(v[i].z) + ")";
  }
  return s;
}

}  // namespace jcf::effects
