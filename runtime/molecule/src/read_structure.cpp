// gemmi::Structure -> atoms (model and altloc selection, elements, limits), and gemmi's
// exceptions -> located errors; shared by the PDB and mmCIF readers.
#include <cmath>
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
      // A line number of a file that was read into memory fits size_t.
      return fail(file, static_cast<std::size_t>(line),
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

}  // namespace jcf::molecule::detail
