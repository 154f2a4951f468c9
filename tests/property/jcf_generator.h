#pragma once
// Random valid JCFs for the property test: every shader kind, every property from its edge
// values (min, max, 0, 1, zero-width ranges) to random interior values, 0..4 lights of each
// type and shadow mode, post chains of any order with repeats, both projections, unused
// definitions and omitted optional keys. docs/jcf.md is the schema it follows.

#include <cstdint>
#include <nlohmann/json.hpp>

namespace jcf::property {

// The JCF for `seed`; the same on every platform (seeded_random.h). Each one is meant to pass
// loadConfigText without errors (warnings allowed): one that does not is a generator bug.
nlohmann::json generateJcf(std::uint64_t seed);

}  // namespace jcf::property
