// Deterministic SSAO hemisphere kernel (Filion & McNaughton random-vector SSAO).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jcf::effects {

struct Vec3f {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

inline constexpr uint64_t kDefaultSsaoSeed = 0x4a4346u;  // "JCF"

// |count| sample offsets in the unit hemisphere z >= 0 (tangent space of the
// hemisphere around +z; the shader turns each into the normal's tangent frame,
// rotated about the normal by the per-pixel random vector). Directions are
// cosine-weighted and stratified: equal-area rings of the unit disc on a
// golden-angle spiral lifted onto the hemisphere (Malley's method), the spiral's
// phase from a fixed-seed PCG32; lengths lerp(0.2, 1, s), s stratified by the
// base-2 radical inverse of the index. Computed in double (sqrt, cos, sin) and
// rounded to float: the same bytes wherever libm's cos and sin are within an ulp
// of double, which rounding to float absorbs except at a float tie (tested by
// golden values). count == 0 gives an empty kernel.
std::vector<Vec3f> ssaoKernel(uint32_t count, uint64_t seed = kDefaultSsaoSeed);

// "vec3(x,y,z),vec3(...)" for -DSSAO_KERNEL=...; the shader also needs
// SSAO_KERNEL_SIZE (see shader_src/post/README.md, ssaoKernelDefines).
std::string glslVec3List(const std::vector<Vec3f>& v);

}  // namespace jcf::effects
