// The compact molecule form (.jcfmol): what a native reader parsed, for a reader that has no
// parser of that format (the browser build has no XML parser for CML; `jcfc serve` hands its
// page every molecule in this form). Versioned, little-endian, every count bounded; the layout
// is docs/runtime.md "The compact molecule form".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "jcf/molecule/molecule.hpp"

namespace jcf::molecule {

inline constexpr std::uint16_t kCompactVersion = 1;
inline constexpr std::size_t kMaxCompactNameBytes = 4096;  // a longer name is cut there

// The molecule as a .jcfmol file's bytes (its bonds as they are: perceived ones included).
std::vector<std::uint8_t> encodeCompact(const Molecule& molecule);

}  // namespace jcf::molecule
