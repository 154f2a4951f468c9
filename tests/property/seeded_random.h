#pragma once
// A reproducible random source for the property tests. std::mt19937_64's output sequence is
// fixed by the standard, but std::uniform_*_distribution's mapping is not, so every mapping
// from raw 64-bit words to values is written out here: a seed gives the same JCF everywhere.

#include <cstdint>
#include <random>
#include <vector>

namespace jcf::property {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, n) for n > 0, by rejection (no modulo bias).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t word = engine_();
    while (word >= limit) word = engine_();
    return word % n;
  }
  // Uniform integer in [lo, hi].
  int between(int lo, int hi) {
    return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }
  // Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(double probability) { return unit() < probability; }

  template <class T>
  const T& pick(const std::vector<T>& options) {
    return options[static_cast<std::size_t>(below(options.size()))];
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace jcf::property
