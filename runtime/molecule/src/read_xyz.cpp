// XYZ: atom count, comment (the molecule name), then `El x y z [extra columns]` per atom. Only the
// first frame of a multi-frame file is read; the element may also be an atomic number.
#include <string>

#include "jcf/molecule/elements.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {

ReadResult readXyz(std::string_view text, const std::string& file) {
  const std::vector<std::string_view> lines = splitLines(text);
  std::size_t first = 0;  // leading blank lines are tolerated
  while (first < lines.size() && trim(lines[first]).empty()) ++first;
  if (first == lines.size()) {
    return fail(file, 1, "empty XYZ file; the first line must be the atom count");
  }
  const std::size_t countLine = first + 1;
  std::uint64_t count = 0;
  if (!parseUnsigned(lines[first], count)) {
    return fail(file, countLine,
                "expected the atom count, got " + quote(trim(lines[first])) +
                    "; the first line of an XYZ file is a single integer");
  }
  if (count == 0) return fail(file, countLine, "atom count is 0; an XYZ file needs atoms");
  if (count > kMaxAtoms) {
    return fail(file, countLine,
                "atom count " + std::to_string(count) + " exceeds the limit of " +
                    std::to_string(kMaxAtoms) + " atoms; split the structure");
  }
  const std::size_t available = lines.size() >= first + 2 ? lines.size() - first - 2 : 0;
  if (count > available) {
    return fail(file, countLine,
                "atom count " + std::to_string(count) + " but only " + std::to_string(available) +
                    " atom lines follow the comment line; fix the count or restore the "
                    "truncated atom lines");
  }
  // At most the lines present, so size_t holds it (32 bits in WebAssembly).
  const auto atomN = static_cast<std::size_t>(count);
  Molecule molecule;
  molecule.bondsFromFile = false;
  molecule.name = std::string(trim(lines[first + 1]));
  molecule.atoms.reserve(atomN);
  for (std::size_t i = 0; i < atomN; ++i) {
    const std::size_t index = first + 2 + i;
    const std::size_t lineNo = index + 1;
    const std::vector<std::string_view> words = splitWords(lines[index]);
    if (words.size() < 4) {
      return fail(file, lineNo,
                  "expected `element x y z`, got " + quote(trim(lines[index])) + "; atom " +
                      std::to_string(i + 1) + " of " + std::to_string(count) +
                      " (is the count on line " + std::to_string(countLine) + " too large?)");
    }
    Atom atom{};
    std::uint64_t number = 0;
    if (parseUnsigned(words[0], number)) {
      if (number > kMaxAtomicNumber) {
        return fail(file, lineNo,
                    "atomic number " + quote(words[0]) + " is above 118; use a symbol or 1..118");
      }
      atom.element = static_cast<std::uint8_t>(number);
    } else if (!resolveElement(words[0], atom.element)) {
      return fail(file, lineNo,
                  "unknown element " + quote(words[0]) +
                      "; use a periodic-table symbol (C, Cl, ...) or Xx for a dummy atom");
    }
    float* coords[3] = {&atom.x, &atom.y, &atom.z};
    for (int k = 0; k < 3; ++k) {
      if (!parseFloat(words[static_cast<std::size_t>(k) + 1], *coords[k])) {
        return fail(file, lineNo,
                    std::string("coordinate ") + "xyz"[k] + " " +
                        quote(words[static_cast<std::size_t>(k) + 1]) +
                        " is not a finite number; write it like 1.234 or -0.5e-3");
      }
    }
    molecule.atoms.push_back(atom);
  }
  // Whatever follows must be blank or the next frame (its count line); anything else means the
  // count on the first line is too small.
  std::size_t next = first + 2 + atomN;
  while (next < lines.size() && trim(lines[next]).empty()) ++next;
  std::uint64_t nextCount = 0;
  if (next < lines.size() && !parseUnsigned(lines[next], nextCount)) {
    return fail(file, next + 1,
                "line after the " + std::to_string(count) + " atoms of line " +
                    std::to_string(countLine) + "'s count is " + quote(trim(lines[next])) +
                    ", not a next frame's count; the atom count is too small, fix it");
  }
  ReadResult result;
  result.molecule = std::move(molecule);
  return result;
}

}  // namespace jcf::molecule::detail
