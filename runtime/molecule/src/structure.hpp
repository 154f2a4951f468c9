// Internal: gemmi's structure model -> our atoms, shared by the PDB and mmCIF readers.
#pragma once

#include <exception>
#include <gemmi/model.hpp>
#include <optional>
#include <string>
#include <vector>

#include "jcf/molecule/molecule.hpp"

namespace jcf::molecule::detail {

struct SelectedAtoms {
  std::vector<Atom> atoms;
  std::vector<int> serials;                  // gemmi's atom serial of each atom (for PDB CONECT)
  std::size_t unknownElements = 0;           // atoms whose element gemmi could not name
  std::vector<std::string> unknownExamples;  // the first few of those, as "ATOM NAME (RES SEQ)"
};

// Picks the options.model-th model and, unless options.allAltlocs, one alternate location per
// atom (highest occupancy, ties: first in the file). Returns "" or what is wrong (no "file:"
// prefix), e.g. a model beyond the last, a non-finite coordinate, more than kMaxAtoms atoms.
std::string selectAtoms(const gemmi::Structure& structure, const ReadOptions& options,
                        SelectedAtoms& out);

// A gemmi exception as our error: "file:line: what" where gemmi names the line.
ReadResult gemmiFailure(const std::string& file, const char* what);

// Runs `read` (gemmi code: nullopt when it succeeded, else the failure to return) with gemmi's
// exceptions turned into our errors, so that neither reader repeats the handlers.
template <class Read>
std::optional<ReadResult> guardGemmi(const std::string& file, Read&& read) {
  try {
    return read();
  } catch (const std::exception& e) {
    return gemmiFailure(file, e.what());
  } catch (...) {
    return gemmiFailure(file, nullptr);
  }
}

}  // namespace jcf::molecule::detail
