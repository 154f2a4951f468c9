// Deterministic noise texture for the SSAO random-vector reflection.
#pragma once

#include <cstdint>
#include <vector>

namespace jcf::effects {

inline constexpr uint64_t kDefaultNoiseSeed = 0x4e4f495345u;  // "NOISE"

// size x size RGBA8 texels, row-major from the bottom row (glTexImage2D order),
// 4 bytes each: a random unit vector (x, y, 0) in the xy plane encoded as
// byte = round((v * 0.5 + 0.5) * 255), so R,G carry x,y, B = 128 (z = 0),
// A = 255. Directions come from rejection sampling the unit disc with a
// fixed-seed PCG32 and one sqrt (no trigonometry: libm sin/cos differ between
// machines), so the bytes are identical everywhere. Upload with REPEAT, NEAREST;
// the shader decodes .xy * 2 - 1 and normalizes. size == 0 gives no bytes.
std::vector<uint8_t> noiseTextureRgba8(uint32_t size, uint64_t seed = kDefaultNoiseSeed);

}  // namespace jcf::effects
