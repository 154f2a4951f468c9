// MDL MOL / SDF, V2000 only: three header lines (line 1 = name), the counts line, the atom block
// (x, y, z in columns 1-30, symbol in 32-34) and the bond block (atoms in columns 1-3 and 4-6,
// type in 7-9). Only the first record of an SDF is read. Fixed columns first; if they do not
// parse, whitespace-separated fields (some writers do not align).
#include <string>

#include "jcf/molecule/elements.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {
namespace {

bool parseAtomFixed(std::string_view line, Atom& atom, std::string_view& symbol) {
  if (line.size() < 32) return false;
  symbol = trim(columns(line, 31, 3));
  return parseFloat(columns(line, 0, 10), atom.x) && parseFloat(columns(line, 10, 10), atom.y) &&
         parseFloat(columns(line, 20, 10), atom.z) && !symbol.empty();
}

bool parseAtomWords(std::string_view line, Atom& atom, std::string_view& symbol) {
  const std::vector<std::string_view> words = splitWords(line);
  if (words.size() < 4) return false;
  symbol = words[3];
  return parseFloat(words[0], atom.x) && parseFloat(words[1], atom.y) &&
         parseFloat(words[2], atom.z);
}

bool parseBondFixed(std::string_view line, std::int64_t& a, std::int64_t& b, std::int64_t& t) {
  return line.size() >= 9 && parseSigned(columns(line, 0, 3), a) &&
         parseSigned(columns(line, 3, 3), b) && parseSigned(columns(line, 6, 3), t);
}

bool parseBondWords(std::string_view line, std::int64_t& a, std::int64_t& b, std::int64_t& t) {
  const std::vector<std::string_view> words = splitWords(line);
  return words.size() >= 3 && parseSigned(words[0], a) && parseSigned(words[1], b) &&
         parseSigned(words[2], t);
}

}  // namespace

ReadResult readMol(std::string_view text, const std::string& file) {
  const std::vector<std::string_view> lines = splitLines(text);
  if (lines.size() < 4) {
    return fail(file, lines.size() + 1,
                "MOL file ends before its counts line (line 4); a MOL file starts with 3 header "
                "lines and the counts line");
  }
  const std::string_view counts = lines[3];
  if (counts.find("V3000") != std::string_view::npos) {
    return fail(file, 4,
                "MDL V3000 is not supported; convert to V2000 (e.g. `obabel in.mol -O out.mol`) "
                "or to another format");
  }
  std::uint64_t atomCount = 0;
  std::uint64_t bondCount = 0;
  if (!parseUnsigned(columns(counts, 0, 3), atomCount) ||
      !parseUnsigned(columns(counts, 3, 3), bondCount)) {
    const std::vector<std::string_view> words = splitWords(counts);
    if (words.size() < 2 || !parseUnsigned(words[0], atomCount) ||
        !parseUnsigned(words[1], bondCount)) {
      return fail(file, 4,
                  "counts line " + quote(counts) +
                      " does not start with the atom and bond counts (columns 1-3 and 4-6)");
    }
  }
  if (atomCount == 0) return fail(file, 4, "atom count is 0; the molecule needs atoms");
  if (atomCount > kMaxAtoms) {
    return fail(file, 4,
                "atom count " + std::to_string(atomCount) + " exceeds the limit of " +
                    std::to_string(kMaxAtoms) + " atoms; split the structure");
  }
  const std::size_t available = lines.size() - 4;
  if (atomCount + bondCount > available) {
    return fail(file, 4,
                "counts line says " + std::to_string(atomCount) + " atoms and " +
                    std::to_string(bondCount) + " bonds but only " + std::to_string(available) +
                    " lines follow; fix the counts or restore the truncated blocks");
  }
  // Both counts fit the lines present, so size_t holds them (32 bits in WebAssembly).
  const auto atomN = static_cast<std::size_t>(atomCount);
  const auto bondN = static_cast<std::size_t>(bondCount);
  Molecule molecule;
  molecule.bondsFromFile = true;
  molecule.name = std::string(trim(lines[0]));
  molecule.atoms.reserve(atomN);
  for (std::size_t i = 0; i < atomN; ++i) {
    const std::string_view line = lines[4 + i];
    const std::size_t lineNo = 5 + i;
    Atom atom{};
    std::string_view symbol;
    if (!parseAtomFixed(line, atom, symbol) && !parseAtomWords(line, atom, symbol)) {
      return fail(file, lineNo,
                  "atom " + std::to_string(i + 1) + " line " + quote(line) +
                      " is not `x y z symbol` (x, y, z finite numbers in columns 1-30, symbol in "
                      "32-34); fix the atom block or the atom count");
    }
    if (!resolveElement(symbol, atom.element)) {
      return fail(file, lineNo,
                  "unknown element " + quote(symbol) +
                      "; use a periodic-table symbol (C, Cl, ...) or * / R# for a dummy atom");
    }
    molecule.atoms.push_back(atom);
  }
  molecule.bonds.reserve(bondN);
  for (std::size_t i = 0; i < bondN; ++i) {
    const std::string_view line = lines[4 + atomN + i];
    const std::size_t lineNo = 5 + atomN + i;
    std::int64_t a = 0, b = 0, type = 0;
    if (!parseBondFixed(line, a, b, type) && !parseBondWords(line, a, b, type)) {
      return fail(file, lineNo,
                  "bond " + std::to_string(i + 1) + " line " + quote(line) +
                      " is not `atom1 atom2 type` (columns 1-3, 4-6, 7-9); fix the bond block or "
                      "the bond count");
    }
    const auto n = static_cast<std::int64_t>(atomCount);
    if (a < 1 || a > n || b < 1 || b > n) {
      return fail(file, lineNo,
                  "bond " + std::to_string(i + 1) + " references atom " +
                      std::to_string(a < 1 || a > n ? a : b) + " but the atoms are numbered 1.." +
                      std::to_string(n) + "; fix the bond block");
    }
    if (a == b) {
      return fail(file, lineNo,
                  "bond " + std::to_string(i + 1) + " joins atom " + std::to_string(a) +
                      " to itself; remove it");
    }
    std::uint8_t order = 1;
    if (type == 2 || type == 3) order = static_cast<std::uint8_t>(type);
    if (type == 4) order = kAromaticBond;
    molecule.bonds.push_back(
        Bond{static_cast<std::uint32_t>(a - 1), static_cast<std::uint32_t>(b - 1), order});
  }
  ReadResult result;
  result.molecule = std::move(molecule);
  return result;
}

}  // namespace jcf::molecule::detail
