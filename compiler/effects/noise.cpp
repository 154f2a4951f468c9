#include "jcf/effects/noise.hpp"

#include <cmath>

#include "jcf/effects/prng.hpp"

namespace jcf::effects {
namespace {

uint8_t encodeUnorm(float v) {
  const float u = (v * 0.5f + 0.5f) * 255.0f;
  const long r = std::lround(u);
  return static_cast<uint8_t>(r < 0 ? 0 : (r > 255 ? 255 : r));
}

}  // namespace

std::vector<uint8_t> noiseTextureRgba8(uint32_t size, uint64_t seed) {
  std::vector<uint8_t> out;
  out.reserve(static_cast<size_t>(size) * size * 4u);
  Pcg32 rng(seed);
  for (uint32_t i = 0; i < size * size; ++i) {
    float x = 0.0f;
    float y = 0.0f;
    float len2 = 0.0f;
    do {
      x = rng.nextFloat01() * 2.0f - 1.0f;
      y = rng.nextFloat01() * 2.0f - 1.0f;
      len2 = x * x + y * y;
    } while (len2 > 1.0f || len2 < 1e-2f);
    const float inv = 1.0f / std::sqrt(len2);
    out.push_back(encodeUnorm(x * inv));
    out.push_back(encodeUnorm(y * inv));
    out.push_back(128u);
    out.push_back(255u);
  }
  return out;
}

}  // namespace jcf::effects
