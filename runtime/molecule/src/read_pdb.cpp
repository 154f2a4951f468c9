// PDB: ATOM/HETATM records in fixed columns (serial 7-11, name 13-16, x 31-38, y 39-46, z 47-54,
// element 77-78), CONECT records (atom serial 7-11, bonded serials 12-16, 17-21, 22-26, 27-31).
// Only the first MODEL is read. The element comes from columns 77-78, else from the atom name
// (column 13 blank or a digit: one letter in column 14; else two letters in 13-14 if they name an
// element, otherwise column 14 alone). A bonded pair listed k times in one CONECT record gets
// order k (capped at 3), as some writers mark double bonds that way; CONECT serials that no atom
// of the first model has are skipped (as Open Babel does). Without CONECT records all bonds are
// perceived; with them, atoms that CONECT bonds keep exactly those bonds and all other atoms
// (typically the standard residues, which PDB leaves to templates) get perceived bonds.
#include <string>
#include <unordered_map>

#include "jcf/molecule/elements.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {
namespace {

bool startsWith(std::string_view line, std::string_view prefix) {
  return line.substr(0, prefix.size()) == prefix;
}

bool isLetter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

// The element from the atom name field (columns 13-16) when columns 77-78 are blank.
std::uint8_t elementFromAtomName(std::string_view name) {
  if (name.size() < 2) {
    const std::string_view t = trim(name);
    return t.size() == 1 ? elementFromSymbol(t) : 0;
  }
  const char c0 = name[0];
  const char c1 = name[1];
  if (c0 == ' ' || (c0 >= '0' && c0 <= '9')) {
    return isLetter(c1) ? elementFromSymbol(name.substr(1, 1)) : 0;
  }
  // Two letters in columns 13-14 name an element ("FE  ", "CL  "), unless the name fills all four
  // columns: then it is a long hydrogen or carbon name like "HG21" or "CD11", element = column 13.
  if (isLetter(c0) && isLetter(c1) && trim(name).size() < 4) {
    const std::uint8_t two = elementFromSymbol(name.substr(0, 2));
    if (two != 0) return two;
  }
  if (isLetter(c0)) return elementFromSymbol(name.substr(0, 1));
  return 0;
}

}  // namespace

ReadResult readPdb(std::string_view text, const std::string& file) {
  const std::vector<std::string_view> lines = splitLines(text);
  Molecule molecule;
  std::unordered_map<std::int64_t, std::uint32_t> serialToIndex;
  std::vector<Bond> bonds;
  std::vector<bool> named;  // atoms that some CONECT record bonds
  bool modelDone = false;
  bool sawConect = false;
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const std::size_t lineNo = i + 1;
    if (startsWith(line, "ENDMDL")) {
      modelDone = true;
      continue;
    }
    if (startsWith(line, "END") && !startsWith(line, "ENDMDL")) break;
    const bool atomRecord = startsWith(line, "ATOM  ") || startsWith(line, "HETATM") ||
                            line == "ATOM" || line == "HETATM";
    if (atomRecord && !modelDone) {
      if (molecule.atoms.size() >= kMaxAtoms) {
        return fail(file, lineNo,
                    "more than " + std::to_string(kMaxAtoms) +
                        " atoms; split the structure (or keep one MODEL)");
      }
      if (line.size() < 54) {
        return fail(file, lineNo,
                    "ATOM/HETATM record is " + std::to_string(line.size()) +
                        " characters; it needs x, y, z in columns 31-54 (fixed columns, not "
                        "whitespace-separated)");
      }
      Atom atom{};
      const char* names[3] = {"x (columns 31-38)", "y (columns 39-46)", "z (columns 47-54)"};
      float* coords[3] = {&atom.x, &atom.y, &atom.z};
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string_view field = columns(line, 30 + 8 * k, 8);
        if (!parseFloat(field, *coords[k])) {
          return fail(file, lineNo,
                      std::string(names[k]) + " is " + quote(field) +
                          ", not a number; PDB coordinates are fixed columns like `  12.345`");
        }
      }
      const std::string_view elementField = trim(columns(line, 76, 2));
      if (!elementField.empty()) {
        if (!resolveElement(elementField, atom.element)) {
          return fail(file, lineNo,
                      "element (columns 77-78) " + quote(elementField) +
                          " is not an element symbol; fix it or blank it to use the atom name");
        }
      } else {
        atom.element = elementFromAtomName(columns(line, 12, 4));
      }
      std::int64_t serial = 0;
      if (parseSigned(columns(line, 6, 5), serial)) {
        serialToIndex[serial] = static_cast<std::uint32_t>(molecule.atoms.size());
      }
      molecule.atoms.push_back(atom);
      named.push_back(false);
      continue;
    }
    if (startsWith(line, "CONECT")) {
      sawConect = true;
      std::int64_t from = 0;
      if (!parseSigned(columns(line, 6, 5), from)) {
        return fail(file, lineNo,
                    "CONECT atom serial (columns 7-11) is " + quote(columns(line, 6, 5)) +
                        ", not a number; fix the record");
      }
      // Serials no atom of the first model has are skipped, as Open Babel does: real files
      // (renumbered atoms, later models) have them.
      auto fromIt = serialToIndex.find(from);
      if (fromIt == serialToIndex.end()) continue;
      std::int64_t partners[4] = {0, 0, 0, 0};
      int partnerCount = 0;
      for (std::size_t k = 0; k < 4; ++k) {
        const std::string_view field = columns(line, 11 + 5 * k, 5);
        if (trim(field).empty()) continue;
        std::int64_t to = 0;
        if (!parseSigned(field, to)) {
          return fail(file, lineNo,
                      "CONECT bonded serial (columns " + std::to_string(12 + 5 * k) + "-" +
                          std::to_string(16 + 5 * k) + ") is " + quote(field) +
                          ", not a number; fix the record");
        }
        auto toIt = serialToIndex.find(to);
        if (toIt == serialToIndex.end()) continue;
        if (toIt->second == fromIt->second) continue;
        partners[partnerCount++] = to;
        named[fromIt->second] = true;
        named[toIt->second] = true;
      }
      for (int k = 0; k < partnerCount; ++k) {
        bool seenBefore = false;
        int repeats = 0;
        for (int m = 0; m < partnerCount; ++m) {
          if (partners[m] == partners[k]) {
            if (m < k) seenBefore = true;
            ++repeats;
          }
        }
        if (seenBefore) continue;
        bonds.push_back(Bond{fromIt->second, serialToIndex[partners[k]],
                             static_cast<std::uint8_t>(repeats > 3 ? 3 : repeats)});
      }
    }
  }
  if (molecule.atoms.empty()) {
    return fail(file, lines.size() + (lines.empty() ? 1 : 0),
                "no ATOM or HETATM records; a PDB file needs atoms in fixed columns");
  }
  molecule.bondsFromFile = sawConect;
  if (sawConect) {
    // CONECT usually covers only HETATM and non-standard residues: atoms no CONECT record bonds
    // get perceived bonds (to any atom), atoms it names keep exactly their CONECT bonds.
    std::vector<Bond> perceived;
    ReadResult refused;
    if (!perceiveForFile(molecule.atoms, file, perceived, warnings, refused.error)) return refused;
    for (const Bond& b : perceived) {
      if (!named[b.a] || !named[b.b]) bonds.push_back(b);
    }
  }
  molecule.bonds = std::move(bonds);
  ReadResult result;
  result.warnings = std::move(warnings);
  result.molecule = std::move(molecule);
  return result;
}

}  // namespace jcf::molecule::detail
