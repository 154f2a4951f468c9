// Fixed-seed PRNG whose output is the same on every machine and standard library.
#pragma once

#include <cstdint>

namespace jcf::effects {

// PCG32 (XSH-RR, O'Neill 2014): 64-bit LCG state, 32-bit output. Only integer
// arithmetic with defined wrap-around, so the sequence is portable.
class Pcg32 {
 public:
  explicit Pcg32(uint64_t seed, uint64_t stream = 0x14057b7ef767814fULL);
  uint32_t nextU32();
  // Uniform in [0, 1): the top 24 bits scaled by 2^-24, exact in float.
  float nextFloat01();

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 0;
};

}  // namespace jcf::effects
