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
// hemisphere around +z; the shader flips each reflected sample into the
// normal's hemisphere). Directions are rejection-sampled from a fixed-seed
// PCG32, lengths scaled by lerp(0.1, 1, (i/count)^2) so samples cluster near
// the origin. Float arithmetic only on exactly representable steps plus one
// sqrt (correctly rounded by IEEE 754), so the bytes are the same everywhere.
// count == 0 gives an empty kernel.
std::vector<Vec3f> ssaoKernel(uint32_t count, uint64_t seed = kDefaultSsaoSeed);

// "vec3(x,y,z),vec3(...)" for -DSSAO_KERNEL=...; the shader also needs
// SSAO_KERNEL_SIZE (see shader_src/post/README.md, ssaoKernelDefines).
std::string glslVec3List(const std::vector<Vec3f>& v);

}  // namespace jcf::effects
