// Element data for molecule rendering: symbols, radii and colours from the Blue Obelisk Data
// Repository (bodr), compiled into the library (element_table.inc, generated once by
// gen_element_table.py; nothing is read from bodr at run time).
#pragma once

#include <cstdint>
#include <string_view>

namespace jcf::molecule {

struct ElementInfo {
  const char* symbol;    // "C", "Cl"; "Xx" for atomic number 0 (unknown / dummy)
  float covalentRadius;  // angstrom (bodr radiusCovalent; 1.50 where bodr has none)
  float vdwRadius;       // angstrom (bodr radiusVDW; 2.00 where bodr has none)
  float color[3];        // RGB 0..1 (bodr elementColor)
};

inline constexpr std::uint8_t kMaxAtomicNumber = 118;

// The data of atomic number z; z > 118 gives the entry of 0 ("Xx").
const ElementInfo& element(std::uint8_t z);

// Case-insensitive symbol lookup ("CL", "Cl", "cl" -> 17). Returns 0 for anything that is not a
// symbol of the table (including "Xx", so callers cannot tell "Xx" from garbage; see
// isDummySymbol).
std::uint8_t elementFromSymbol(std::string_view symbol);

// Symbols that files use for dummy / query / unknown atoms and that map to atomic number 0:
// "Xx", "X", "Du", "*", "Q", "A", "R", "R#", "L", "LP" (case-insensitive).
bool isDummySymbol(std::string_view symbol);

// Ball-and-stick geometry. The atom sphere radius is 0.25 x the van der Waals radius (as in
// common ball-and-stick defaults: carbon 1.70 A -> 0.425 A, hydrogen 1.20 A -> 0.30 A); every bond
// is a cylinder of radius kBondRadius. The covalent radius is used only for bond perception.
inline constexpr float kDisplayRadiusScale = 0.25f;
inline constexpr float kBondRadius = 0.15f;  // angstrom
float atomDisplayRadius(std::uint8_t z);

}  // namespace jcf::molecule
