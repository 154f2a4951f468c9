#include "jcf/effects/prng.hpp"

namespace jcf::effects {

Pcg32::Pcg32(uint64_t seed, uint64_t stream) : inc_((stream << 1u) | 1u) {
  nextU32();
  state_ += seed;
  nextU32();
}

uint32_t Pcg32::nextU32() {
  const uint64_t old = state_;
  state_ = old * 6364136223846793005ULL + inc_;
  const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
  const auto rot = static_cast<uint32_t>(old >> 59u);
  return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

float Pcg32::nextFloat01() { return static_cast<float>(nextU32() >> 8u) * (1.0f / 16777216.0f); }

}  // namespace jcf::effects
