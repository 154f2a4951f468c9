#include "jcf/effects/ssao_kernel.hpp"

#include <cmath>

#include "jcf/effects/glsl_format.hpp"
#include "jcf/effects/prng.hpp"

namespace jcf::effects {

std::vector<Vec3f> ssaoKernel(uint32_t count, uint64_t seed) {
  std::vector<Vec3f> out;
  out.reserve(count);
  Pcg32 rng(seed);
  for (uint32_t i = 0; i < count; ++i) {
    Vec3f v;
    float len2 = 0.0f;
    // Rejection sampling in the unit half ball (z in [0,1)), away from the origin
    // so the normalization below is well defined.
    do {
      v.x = rng.nextFloat01() * 2.0f - 1.0f;
      v.y = rng.nextFloat01() * 2.0f - 1.0f;
      v.z = rng.nextFloat01();
      len2 = v.x * v.x + v.y * v.y + v.z * v.z;
    } while (len2 > 1.0f || len2 < 1e-4f);
    const float invLen = 1.0f / std::sqrt(len2);
    const float t = static_cast<float>(i) / static_cast<float>(count);
    const float scale = 0.1f + 0.9f * (t * t);  // in [0.1, 1): clustered near the centre
    v.x = v.x * invLen * scale;
    v.y = v.y * invLen * scale;
    v.z = v.z * invLen * scale;
    out.push_back(v);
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
