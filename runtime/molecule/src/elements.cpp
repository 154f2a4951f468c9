#include "jcf/molecule/elements.hpp"

#include <array>

namespace jcf::molecule {
namespace {

constexpr std::array<ElementInfo, 119> kElements = {{
#include "element_table.inc"
}};

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

}  // namespace

const ElementInfo& element(std::uint8_t z) {
  return z <= kMaxAtomicNumber ? kElements[z] : kElements[0];
}

std::uint8_t elementFromSymbol(std::string_view symbol) {
  if (symbol.empty() || symbol.size() > 3) return 0;
  for (std::size_t z = 1; z < kElements.size(); ++z) {
    if (equalsIgnoreCase(symbol, kElements[z].symbol)) return static_cast<std::uint8_t>(z);
  }
  return 0;
}

bool isDummySymbol(std::string_view symbol) {
  for (std::string_view dummy : {"Xx", "X", "Du", "*", "Q", "A", "R", "R#", "L", "LP"}) {
    if (equalsIgnoreCase(symbol, dummy)) return true;
  }
  return false;
}

float atomDisplayRadius(std::uint8_t z) { return kDisplayRadiusScale * element(z).vdwRadius; }

}  // namespace jcf::molecule
