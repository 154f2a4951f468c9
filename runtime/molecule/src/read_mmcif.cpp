// mmCIF through gemmi. Compiled as C++17 (runtime/molecule/CMakeLists.txt): gemmi 0.5.7's
// cifdoc.hpp does not compile with clang in C++20 (a vector of an incomplete type in an inline
// constructor). Bonds are all perceived: struct_conn (disulfides, links) and chem_comp_bond are
// ignored, so one rule covers every mmCIF file.
#include <gemmi/cif.hpp>
#include <gemmi/mmcif.hpp>
#include <string>
#include <vector>

#include "structure.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {
namespace {

// gemmi 0.5.7 skips the whole _atom_site loop when one of id, label_alt_id, label_asym_id,
// occupancy, B_iso_or_equiv or auth_seq_id is missing, though only coordinates and names matter
// here; files written by PyMOL and other programs omit some. Missing ones are added with what
// they mean when absent (auth_seq_id = label_seq_id, no altloc, full occupancy).
// Also returns what is wrong with the loop, where gemmi has undefined behaviour (found by the
// fuzzer): it compares residue names with shifts of signed char (Residue::is_water), so values
// must be ASCII, and it reads integers without an overflow check, so no value may start with more
// than 9 digits.
std::string completeAtomSite(gemmi::cif::Loop& loop) {
  const std::size_t width = loop.width();
  if (width == 0 || loop.values.size() % width != 0) return {};
  const std::size_t rows = loop.length();
  for (std::size_t v = 0; v < loop.values.size(); ++v) {
    const std::string& value = loop.values[v];
    const auto where = [&] {
      return "_atom_site row " + std::to_string(v / width + 1) + ", " + loop.tags[v % width];
    };
    for (char c : value) {
      if (static_cast<unsigned char>(c) >= 0x80) {
        return where() + ": non-ASCII byte; atom site values are ASCII";
      }
    }
    std::size_t i = 0;
    while (i < value.size() && (value[i] == ' ' || value[i] == '+' || value[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i + digits < value.size() && value[i + digits] >= '0' && value[i + digits] <= '9') {
      ++digits;
    }
    if (digits > 9) return where() + " starts with more than 9 digits; it is no coordinate or id";
  }
  struct Column {
    const char* tag;
    const char* copyOf;  // a column to copy, or nullptr
    const char* value;   // else this value ("" = the row number)
  };
  const Column wanted[] = {{"_atom_site.id", nullptr, ""},
                           {"_atom_site.label_alt_id", nullptr, "."},
                           {"_atom_site.label_asym_id", "_atom_site.auth_asym_id", "A"},
                           {"_atom_site.occupancy", nullptr, "1"},
                           {"_atom_site.B_iso_or_equiv", nullptr, "?"},
                           {"_atom_site.auth_seq_id", "_atom_site.label_seq_id", "."}};
  std::vector<std::vector<std::string>> added;
  for (const Column& c : wanted) {
    if (loop.find_tag(c.tag) >= 0) continue;
    const int from = c.copyOf ? loop.find_tag(c.copyOf) : -1;
    std::vector<std::string> column(rows);
    for (std::size_t r = 0; r < rows; ++r) {
      column[r] = from >= 0  ? loop.values[r * width + static_cast<std::size_t>(from)]
                  : *c.value ? std::string(c.value)
                             : std::to_string(r + 1);
    }
    loop.tags.push_back(c.tag);
    added.push_back(std::move(column));
  }
  if (added.empty()) return {};
  std::vector<std::string> values;
  values.reserve(rows * loop.tags.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t col = 0; col < width; ++col)
      values.push_back(std::move(loop.values[r * width + col]));
    for (std::vector<std::string>& column : added) values.push_back(std::move(column[r]));
  }
  loop.values = std::move(values);
  return {};
}

}  // namespace

ReadResult readMmcif(std::string_view text, const std::string& file, const ReadOptions& options) {
  SelectedAtoms selected;
  bool smallMolecule = false;
  auto failed = guardGemmi(file, [&]() -> std::optional<ReadResult> {
    gemmi::cif::Document doc = gemmi::cif::read_memory(text.data(), text.size(), file.c_str());
    if (doc.blocks.empty()) {
      return fail(file, 1, "no data_ block; an mmCIF file starts with data_NAME");
    }
    // The first block with atom sites (deposition files may carry restraints in others).
    gemmi::cif::Block* block = &doc.blocks[0];
    gemmi::cif::Item* atomSite = nullptr;
    for (gemmi::cif::Block& b : doc.blocks) {
      for (gemmi::cif::Item& item : b.items) {
        if (item.type == gemmi::cif::ItemType::Loop &&
            item.loop.find_tag("_atom_site.cartn_x") >= 0) {
          atomSite = &item;
          break;
        }
      }
      if (atomSite) {
        block = &b;
        break;
      }
    }
    smallMolecule = block->has_tag("_atom_site_fract_x") || block->has_tag("_atom_site.fract_x");
    if (atomSite) {  // else: no atoms, reported below
      if (std::string e = completeAtomSite(atomSite->loop); !e.empty()) {
        ReadResult result;
        result.error = file + ": " + e;
        return result;
      }
      // gemmi gets the atom sites only: nothing else is used here, and every other category it
      // would interpret (entities, assemblies, secondary structure, SIFTS) is more code to trust.
      gemmi::cif::Block atomsOnly(block->name);
      atomsOnly.items.push_back(std::move(*atomSite));
      const gemmi::Structure structure = gemmi::make_structure_from_block(atomsOnly);
      if (std::string e = selectAtoms(structure, options, selected); !e.empty()) {
        ReadResult result;
        result.error = file + ": " + e;
        return result;
      }
    }
    return std::nullopt;
  });
  if (failed) return std::move(*failed);
  if (selected.atoms.empty()) {
    ReadResult result;
    result.error =
        file + ": no atoms: no _atom_site loop with Cartn_x, Cartn_y, Cartn_z" +
        (smallMolecule ? " (this is a small-molecule CIF with fractional coordinates; convert it, "
                         "e.g. `obabel -icif FILE -oxyz`)"
                       : "; an mmCIF file lists its atoms in _atom_site");
    return result;
  }
  ReadResult result;
  if (selected.unknownElements > 0) {
    std::string examples;
    for (const std::string& e : selected.unknownExamples)
      examples += (examples.empty() ? "" : ", ") + e;
    result.warnings.push_back(file + ": " + std::to_string(selected.unknownElements) +
                              " atoms have an unknown _atom_site.type_symbol (" + examples +
                              (selected.unknownElements > 3 ? ", ..." : "") +
                              "); drawn as unknown (Xx)");
  }
  Molecule molecule;
  molecule.atoms = std::move(selected.atoms);
  molecule.bondsFromFile = false;
  result.molecule = std::move(molecule);
  return result;
}

}  // namespace jcf::molecule::detail
