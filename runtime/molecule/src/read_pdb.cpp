// PDB through gemmi, plus what gemmi's PDB reader leaves to us:
// - It does not check numbers (junk coordinates read as 0), so coordinate columns 31-54 of every
//   ATOM/HETATM record are checked here first, with the old located errors.
// - It ignores CONECT (gemmi 0.5.7), so CONECT records are read here: atoms CONECT names keep
//   exactly those bonds (a pair listed k times in one record gets order k, capped at 3, as some
//   writers mark double bonds that way), all other atoms (the standard residues, which PDB leaves
//   to templates) get perceived bonds. Serials no selected atom has are skipped, as Open Babel
//   does (renumbered atoms, other models, altlocs not chosen).
// - Legacy files (before format 3.0, 2007) have no element in columns 77-78: blank, or a segment
//   id / serial spilling there (then columns 79-80 hold no charge either, which gemmi refuses).
//   The element is inferred here from the atom name (inferElement: the rules of Open Babel and
//   Biopython) and written into columns 77-78 of a copy of the text that gemmi reads; junk in
//   79-80 is blanked. gemmi's own name rule is not used: it misses left-justified names such as
//   AMBER's "CH3 ". One summarized warning says which records got an inferred element.
#include <cstdio>
#include <gemmi/pdb.hpp>
#include <string>
#include <unordered_map>

#include "jcf/molecule/elements.hpp"
#include "structure.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {
namespace {

// gemmi compares record names on their first 4 characters, case-insensitively.
bool isRecord(std::string_view line, std::string_view name4) {
  if (line.size() < name4.size()) return false;
  for (std::size_t i = 0; i < name4.size(); ++i) {
    char c = line[i];
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c != name4[i]) return false;
  }
  return true;
}

bool isAlpha(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

// "3-9, 12, 15-20, ..." for the first few runs of line numbers.
std::string lineRanges(const std::vector<std::size_t>& lines) {
  std::string out;
  std::size_t runs = 0;
  for (std::size_t i = 0; i < lines.size();) {
    std::size_t j = i;
    while (j + 1 < lines.size() && lines[j + 1] == lines[j] + 1) ++j;
    if (runs++ == 4) return out + ", ...";
    out += (out.empty() ? "" : ", ") + std::to_string(lines[i]);
    if (j > i) out += "-" + std::to_string(lines[j]);
    i = j + 1;
  }
  return out;
}

// Decimal, or hybrid-36 ("A0000") as gemmi reads ATOM serials above 99,999.
bool readSerial(std::string_view field, std::int64_t& out) {
  if (parseSigned(field, out)) return true;
  const std::string_view t = trim(field);
  if (t.size() != 5 || t[0] < 'A' || t[0] > 'Z') return false;
  for (char c : t) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return false;
  }
  out = gemmi::pdb_impl::read_serial(t.data());
  return true;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::uint8_t symbolZ(char a, char b) {
  const char s[2] = {a, b};
  return elementFromSymbol(std::string_view(s, b == '\0' ? 1 : 2));
}

// The element of an atom name (columns 13-16), the PDB convention that element symbols are
// right-justified in columns 13-14: " CA " is carbon, "CA  " calcium. Then as Open Babel and
// Biopython: a leading digit or blank means a one-letter element in column 14 ("1HB ", " N  ");
// a 4-character name starting with H is a hydrogen ("HG21"); ATOM records (standard residues)
// have one-letter elements; otherwise two letters when they name an element ("FE  ", "CL1 "),
// else the first letter ("CH3 ", "C1'"). 0 when nothing fits.
std::uint8_t inferElement(std::string_view name4, bool hetatm) {
  char n[4] = {' ', ' ', ' ', ' '};
  for (std::size_t i = 0; i < name4.size() && i < 4; ++i) n[i] = upper(name4[i]);
  if (n[0] == ' ' || isDigit(n[0])) return isAlpha(n[1]) ? symbolZ(n[1], '\0') : 0;
  if (!isAlpha(n[0])) return 0;
  if (n[0] == 'H' && n[3] != ' ') return 1;
  if (hetatm && isAlpha(n[1])) {
    if (const std::uint8_t two = symbolZ(n[0], n[1]); two != 0) return two;
  }
  return symbolZ(n[0], '\0');
}

// Columns 79-80 as gemmi accepts a charge: blank, "2+", "+2", or a digit alone.
bool chargeOk(char a, char b) {
  const auto blank = [](char c) { return c == ' ' || c == '\0'; };
  const auto sign = [&](char c) { return c == '+' || c == '-' || blank(c); };
  if (blank(a) && blank(b)) return true;
  if (isDigit(a)) return sign(b);
  if (isDigit(b)) return sign(a);
  return !isDigit(a) && !isDigit(b);  // gemmi ignores a field without digits
}

// gemmi reads 120 characters of a line and skips the rest up to the newline, but stops skipping
// at a NUL or a byte >= 0x80 (its getc returns a signed char) and reads the rest as a line.
constexpr std::size_t kGemmiLine = 120;

struct LegacyFix {
  std::size_t line;      // 0-based index
  std::uint8_t element;  // inferred, 0 = none
  bool fixElement;
  bool blankCharge;
};

struct Conect {
  std::int64_t from;
  std::int64_t to[4];
  int count;
};

}  // namespace

ReadResult readPdb(std::string_view text, const std::string& file, const ReadOptions& options) {
  // A UTF-8 byte order mark (some editors write one) is not part of the first record.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::vector<std::string_view> lines = splitLines(text);
  std::vector<Conect> conects;
  std::vector<std::size_t> inferredLines;  // 1-based, in the selected model
  std::vector<LegacyFix> fixes;            // records whose columns 77-80 are rewritten
  std::size_t badCharges = 0;              // in the selected model
  std::size_t atomRecords = 0;
  std::size_t modelRecords = 0;  // ATOM/HETATM records of the selected model
  bool longLines = false;
  int modelOrdinal = 0;  // as gemmi counts: MODEL, or the first atom after ENDMDL, opens one
  bool modelOpen = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const std::size_t lineNo = i + 1;
    // gemmi reads record names with shifts of (signed) char: bytes >= 0x80 there are undefined
    // behaviour in it, and never a PDB record.
    if (line.size() > kGemmiLine) longLines = true;
    // gemmi reads record names with shifts of (signed) char: bytes >= 0x80 there are undefined
    // behaviour in it, and never a PDB record.
    for (std::size_t k = 0; k < line.size() && k < 7; ++k) {
      if (static_cast<unsigned char>(line[k]) >= 0x80) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(line[k]));
        return fail(file, lineNo,
                    std::string("byte ") + hex + " in column " + std::to_string(k + 1) +
                        " (the record name); PDB files are ASCII text (UTF-16 or binary? save "
                        "it as plain ASCII)");
      }
    }
    // gemmi measures a line with strlen and then skips the next one up to its newline.
    if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos) {
      return fail(file, lineNo,
                  "NUL byte in column " + std::to_string(nul + 1) +
                      "; PDB files are text (UTF-16, or a damaged download?)");
    }
    if (isRecord(line, "ENDM")) {
      modelOpen = false;
      continue;
    }
    // gemmi stops at END followed by nothing, a control byte or one of " !\"#$%&'()*+,-./".
    if (isRecord(line, "END") &&
        (line.size() == 3 || (static_cast<unsigned char>(line[3]) & ~0x20u & ~0xfu) == 0)) {
      break;
    }
    if (isRecord(line, "MODE")) {
      ++modelOrdinal;
      modelOpen = true;
      continue;
    }
    if (isRecord(line, "ATOM") || isRecord(line, "HETA")) {
      if (!modelOpen) {
        ++modelOrdinal;
        modelOpen = true;
      }
      ++atomRecords;
      // gemmi compares residue names with the same signed shifts (Residue::is_water).
      for (std::size_t k = 0; k < line.size(); ++k) {
        if (static_cast<unsigned char>(line[k]) >= 0x80) {
          return fail(file, lineNo,
                      "non-ASCII byte in column " + std::to_string(k + 1) +
                          " of an ATOM/HETATM record; names and numbers there are ASCII");
        }
      }
      if (modelOrdinal == options.model && ++modelRecords > kMaxAtoms) {
        return fail(file, lineNo,
                    "more than " + std::to_string(kMaxAtoms) +
                        " atoms in the model; split the structure (or keep one MODEL)");
      }
      if (line.size() < 54) {
        return fail(file, lineNo,
                    "ATOM/HETATM record is " + std::to_string(line.size()) +
                        " characters; it needs x, y, z in columns 31-54 (fixed columns, not "
                        "whitespace-separated)");
      }
      const char* names[3] = {"x (columns 31-38)", "y (columns 39-46)", "z (columns 47-54)"};
      for (std::size_t k = 0; k < 3; ++k) {
        const std::string_view field = columns(line, 30 + 8 * k, 8);
        float value = 0.0f;
        if (!parseFloat(field, value)) {
          return fail(file, lineNo,
                      std::string(names[k]) + " is " + quote(field) +
                          ", not a number; PDB coordinates are fixed columns like `  12.345`");
        }
      }
      // gemmi takes columns 77-78 when either is a letter and names an element.
      const char c76 = line.size() > 76 ? line[76] : ' ';
      const char c77 = line.size() > 77 ? line[77] : ' ';
      const char symbol[3] = {c76, c77, '\0'};
      const bool given =
          (isAlpha(c76) || isAlpha(c77)) && (gemmi::find_element(symbol) != gemmi::El::X ||
                                             isDummySymbol(trim(std::string_view(symbol, 2))));
      const bool badCharge =
          !chargeOk(line.size() > 78 ? line[78] : ' ', line.size() > 79 ? line[79] : ' ');
      if (!given || badCharge) {
        fixes.push_back(LegacyFix{
            i, given ? std::uint8_t{0} : inferElement(columns(line, 12, 4), isRecord(line, "HETA")),
            !given, badCharge});
        if (modelOrdinal == options.model) {
          if (!given) inferredLines.push_back(lineNo);
          if (badCharge) ++badCharges;
        }
      }
      continue;
    }
    if (isRecord(line, "CONE")) {
      Conect c{};
      if (!readSerial(columns(line, 6, 5), c.from)) {
        return fail(file, lineNo,
                    "CONECT atom serial (columns 7-11) is " + quote(columns(line, 6, 5)) +
                        ", not a number; fix the record");
      }
      for (std::size_t k = 0; k < 4; ++k) {
        const std::string_view field = columns(line, 11 + 5 * k, 5);
        if (trim(field).empty()) continue;
        if (!readSerial(field, c.to[c.count])) {
          return fail(file, lineNo,
                      "CONECT bonded serial (columns " + std::to_string(12 + 5 * k) + "-" +
                          std::to_string(16 + 5 * k) + ") is " + quote(field) +
                          ", not a number; fix the record");
        }
        ++c.count;
      }
      conects.push_back(c);
    }
  }
  if (atomRecords == 0) {
    return fail(file, lines.size() + (lines.empty() ? 1 : 0),
                "no ATOM or HETATM records; a PDB file needs atoms in fixed columns");
  }

  // gemmi wants each ATOM line to end in a newline (it counts it in the length), reads columns
  // 77-80 itself and at most 120 characters a line: give it a rewritten copy only when one of
  // those needs fixing.
  std::string fixed;
  std::string_view forGemmi = text;
  if (!fixes.empty() || longLines || (!text.empty() && text.back() != '\n')) {
    fixed.reserve(text.size() + 81 * fixes.size() / 4 + 1);
    std::size_t nextFix = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::size_t start = fixed.size();
      fixed.append(lines[i].substr(0, kGemmiLine));
      if (nextFix < fixes.size() && fixes[nextFix].line == i) {
        const LegacyFix& f = fixes[nextFix++];
        if (fixed.size() - start < 80) fixed.resize(start + 80, ' ');
        if (f.fixElement) {
          const char* sym = f.element != 0 ? element(f.element).symbol : "";
          const bool two = sym[0] != '\0' && sym[1] != '\0';
          fixed[start + 76] = two ? upper(sym[0]) : ' ';
          fixed[start + 77] = two ? upper(sym[1]) : (sym[0] != '\0' ? sym[0] : ' ');
        }
        if (f.blankCharge) fixed[start + 78] = fixed[start + 79] = ' ';
      }
      fixed += '\n';
    }
    forGemmi = fixed;
  }
  SelectedAtoms selected;
  auto failed = guardGemmi(file, [&]() -> std::optional<ReadResult> {
    const gemmi::Structure structure =
        gemmi::read_pdb_from_memory(forGemmi.data(), forGemmi.size(), file);
    if (std::string e = selectAtoms(structure, options, selected); !e.empty()) {
      ReadResult result;
      result.error = file + ": " + e;
      return result;
    }
    return std::nullopt;
  });
  if (failed) return std::move(*failed);
  if (selected.atoms.empty()) {
    ReadResult result;
    result.error = file + ": model " + std::to_string(options.model) +
                   " has no ATOM or HETATM records; choose another model";
    return result;
  }

  ReadResult result;
  if (!inferredLines.empty() || badCharges > 0) {
    std::string w = file + ":" + std::to_string(inferredLines.empty() ? 1 : inferredLines.front()) +
                    ": " + std::to_string(inferredLines.size()) + " of " +
                    std::to_string(modelRecords) +
                    " records have no element symbol in columns 77-78 (blank, or a legacy "
                    "segment id / serial there; " +
                    (inferredLines.size() == 1 ? "line " : "lines ") + lineRanges(inferredLines) +
                    "): element inferred from the atom name";
    if (badCharges > 0) {
      w += "; columns 79-80 of " + std::to_string(badCharges) + " records are no charge: ignored";
    }
    if (selected.unknownElements > 0) {
      w += "; " + std::to_string(selected.unknownElements) + " still unknown, drawn as Xx (";
      for (std::size_t k = 0; k < selected.unknownExamples.size(); ++k) {
        w += (k ? ", " : "") + selected.unknownExamples[k];
      }
      w += selected.unknownElements > selected.unknownExamples.size() ? ", ...)" : ")";
    }
    result.warnings.push_back(std::move(w));
  }

  Molecule molecule;
  molecule.atoms = std::move(selected.atoms);
  std::unordered_map<std::int64_t, std::uint32_t> serialToIndex;
  for (std::size_t i = 0; i < selected.serials.size(); ++i) {
    serialToIndex[selected.serials[i]] = static_cast<std::uint32_t>(i);
  }
  std::vector<Bond> bonds;
  std::vector<bool> named(molecule.atoms.size(), false);  // atoms some CONECT record bonds
  for (const Conect& c : conects) {
    const auto fromIt = serialToIndex.find(c.from);
    if (fromIt == serialToIndex.end()) continue;
    for (int k = 0; k < c.count; ++k) {
      const auto toIt = serialToIndex.find(c.to[k]);
      if (toIt == serialToIndex.end() || toIt->second == fromIt->second) continue;
      bool seenBefore = false;
      int repeats = 0;
      for (int m = 0; m < c.count; ++m) {
        if (c.to[m] == c.to[k]) {
          if (m < k) seenBefore = true;
          ++repeats;
        }
      }
      named[fromIt->second] = true;
      named[toIt->second] = true;
      if (seenBefore) continue;
      bonds.push_back(
          Bond{fromIt->second, toIt->second, static_cast<std::uint8_t>(repeats > 3 ? 3 : repeats)});
    }
  }
  molecule.bondsFromFile = !conects.empty();
  if (molecule.bondsFromFile) {
    // CONECT usually covers only HETATM and non-standard residues: atoms no CONECT record bonds
    // get perceived bonds (to any atom), atoms it names keep exactly their CONECT bonds.
    std::vector<Bond> perceived;
    ReadResult refused;
    if (!perceiveForFile(molecule.atoms, file, perceived, result.warnings, refused.error))
      return refused;
    for (const Bond& b : perceived) {
      if (!named[b.a] || !named[b.b]) bonds.push_back(b);
    }
  }
  molecule.bonds = std::move(bonds);
  result.molecule = std::move(molecule);
  return result;
}

}  // namespace jcf::molecule::detail
