// gemmi::Structure -> atoms (model and altloc selection, elements, limits), gemmi's exceptions ->
// located errors, and the mmCIF reader. mmCIF bonds are all perceived: struct_conn (disulfides,
// links) is ignored, as are chem_comp_bond templates, so one rule covers every mmCIF file.
#include <cmath>
#include <gemmi/cif.hpp>
#include <gemmi/mmcif.hpp>
#include <string>
#include <unordered_map>

#include "jcf/molecule/elements.hpp"
#include "structure.hpp"
#include "text_util.hpp"

namespace jcf::molecule::detail {
namespace {

// gemmi messages can hold raw input (a whole PDB line); keep them one printable line.
std::string oneLine(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') {
      out += "; ";
    } else if (c == '\r' || c == '\t') {
      out += ' ';
    } else {
      const unsigned char u = static_cast<unsigned char>(c);
      out += (u >= 32 && u < 127) ? c : '?';
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

std::string describe(const gemmi::Atom& atom, const gemmi::Residue& residue,
                     const gemmi::Chain& chain) {
  return "atom '" + oneLine(atom.name) + "' of " + oneLine(residue.name) + " " +
         oneLine(residue.seqid.str()) + (chain.name.empty() ? "" : " chain " + oneLine(chain.name));
}

// gemmi 0.5.7 skips the whole _atom_site loop when one of id, label_alt_id, label_asym_id,
// occupancy, B_iso_or_equiv or auth_seq_id is missing, though only coordinates and names matter
// here; files written by PyMOL and other programs omit some. Missing ones are added with what
// they mean when absent (auth_seq_id = label_seq_id, no altloc, full occupancy).
void completeAtomSite(gemmi::cif::Block& block) {
  const gemmi::cif::Item* item =
      block.find_loop_item("_atom_site.cartn_x");  // lower case: gemmi 0.5.7 compares it as is
  if (!item) return;
  gemmi::cif::Loop& loop = const_cast<gemmi::cif::Item*>(item)->loop;
  const std::size_t width = loop.width();
  if (width == 0 || loop.values.size() % width != 0) return;
  const std::size_t rows = loop.length();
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
  if (added.empty()) return;
  std::vector<std::string> values;
  values.reserve(rows * loop.tags.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t col = 0; col < width; ++col)
      values.push_back(std::move(loop.values[r * width + col]));
    for (std::vector<std::string>& column : added) values.push_back(std::move(column[r]));
  }
  loop.values = std::move(values);
}

}  // namespace

ReadResult gemmiFailure(const std::string& file, const char* what) {
  std::string message = oneLine(what ? what : "unknown error");
  // gemmi's PDB reader: "Problem in line N: what".
  const std::string_view problem = "Problem in line ";
  if (message.compare(0, problem.size(), problem) == 0) {
    const std::size_t colon = message.find(':', problem.size());
    std::uint64_t line = 0;
    if (colon != std::string::npos &&
        parseUnsigned(std::string_view(message).substr(problem.size(), colon - problem.size()),
                      line)) {
      return fail(file, line,
                  std::string(trim(std::string_view(message).substr(colon + 1))) +
                      "; fix or remove the record");
    }
  }
  ReadResult result;
  // The CIF parser (PEGTL) already says "file:line:column(byte): what".
  result.error = message.compare(0, file.size() + 1, file + ":") == 0
                     ? message
                     : file + ": " + message + "; is it really this format?";
  return result;
}

std::string selectAtoms(const gemmi::Structure& structure, const ReadOptions& options,
                        SelectedAtoms& out) {
  const std::size_t modelCount = structure.models.size();
  if (modelCount == 0) return {};  // no atoms at all: the reader says so
  if (options.model < 1 || static_cast<std::size_t>(options.model) > modelCount) {
    return "model " + std::to_string(options.model) + " requested but the file has " +
           std::to_string(modelCount) + (modelCount == 1 ? " model" : " models") + "; choose 1.." +
           std::to_string(modelCount);
  }
  const gemmi::Model& model = structure.models[static_cast<std::size_t>(options.model) - 1];

  // An altloc group is one atom name at one residue position of a chain (the residue name is
  // left out so that microheterogeneity, two residue types at one position, is one group).
  std::unordered_map<std::string, const gemmi::Atom*> best;
  const auto groupKey = [](const gemmi::Chain& c, const gemmi::Residue& r, const gemmi::Atom& a) {
    return c.name + '\x1f' + r.seqid.str() + '\x1f' + r.segment + '\x1f' + a.name;
  };
  if (!options.allAltlocs) {
    for (const gemmi::Chain& chain : model.chains) {
      for (const gemmi::Residue& residue : chain.residues) {
        for (const gemmi::Atom& atom : residue.atoms) {
          if (atom.altloc == '\0') continue;
          const gemmi::Atom*& slot = best[groupKey(chain, residue, atom)];
          if (!slot || atom.occ > slot->occ) slot = &atom;  // ties keep the first
        }
      }
    }
  }
  for (const gemmi::Chain& chain : model.chains) {
    for (const gemmi::Residue& residue : chain.residues) {
      for (const gemmi::Atom& atom : residue.atoms) {
        if (!options.allAltlocs && atom.altloc != '\0' &&
            best[groupKey(chain, residue, atom)] != &atom) {
          continue;
        }
        if (out.atoms.size() >= kMaxAtoms) {
          return "more than " + std::to_string(kMaxAtoms) +
                 " atoms in the model; split the structure";
        }
        const double p[3] = {atom.pos.x, atom.pos.y, atom.pos.z};
        for (double v : p) {
          if (!std::isfinite(v) || std::fabs(v) > 1.0e30) {
            return describe(atom, residue, chain) +
                   " has no finite coordinate (Cartn_x, Cartn_y, Cartn_z must be numbers, not ? or "
                   ".); fix "
                   "its record";
          }
        }
        int z = atom.element.atomic_number();
        if (z <= 0 || z > kMaxAtomicNumber) {
          z = 0;
          if (++out.unknownElements <= 3)
            out.unknownExamples.push_back(describe(atom, residue, chain));
        }
        out.atoms.push_back(Atom{static_cast<std::uint8_t>(z), static_cast<float>(p[0]),
                                 static_cast<float>(p[1]), static_cast<float>(p[2])});
        out.serials.push_back(atom.serial);
      }
    }
  }
  return {};
}

ReadResult readMmcif(std::string_view text, const std::string& file, const ReadOptions& options) {
  SelectedAtoms selected;
  bool smallMolecule = false;
  try {
    gemmi::cif::Document doc = gemmi::cif::read_memory(text.data(), text.size(), file.c_str());
    if (doc.blocks.empty()) {
      return fail(file, 1, "no data_ block; an mmCIF file starts with data_NAME");
    }
    gemmi::cif::Block& block = doc.blocks[0];
    completeAtomSite(block);
    smallMolecule = block.has_tag("_atom_site_fract_x") || block.has_tag("_atom_site.fract_x");
    const gemmi::Structure structure = gemmi::make_structure(doc);
    if (std::string e = selectAtoms(structure, options, selected); !e.empty()) {
      ReadResult result;
      result.error = file + ": " + e;
      return result;
    }
  } catch (const std::exception& e) {
    return gemmiFailure(file, e.what());
  } catch (...) {
    return gemmiFailure(file, nullptr);
  }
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
