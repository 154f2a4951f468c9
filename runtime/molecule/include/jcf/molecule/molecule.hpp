// Molecule files -> atoms and bonds for the renderer: XYZ, MDL MOL/SDF (V2000), PDB, mmCIF and
// CML. PDB and mmCIF (also gzip-compressed) are parsed by gemmi; XYZ, MOL/SDF and CML by our own
// readers (pugixml for CML's XML).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jcf::molecule {

struct Atom {
  std::uint8_t element;  // atomic number, 0 = unknown / dummy
  float x, y, z;         // angstrom
};

// Bond orders: 1, 2, 3 as in the file; kAromaticBond for MDL type 4 / CML "A"; perceived bonds
// and PDB CONECT bonds without repeats are 1.
inline constexpr std::uint8_t kAromaticBond = 4;

struct Bond {
  std::uint32_t a, b;  // 0-based atom indices, a < b
  std::uint8_t order;
};

struct Molecule {
  std::string name;
  std::vector<Atom> atoms;
  std::vector<Bond> bonds;  // sorted by (a, b), no duplicates, no self bonds
  bool bondsFromFile;       // false: perceived by perceiveBonds (XYZ, mmCIF, PDB without CONECT)
};

// Compact: the .jcfmol form a native reader wrote (compact.hpp), for readers without a parser.
enum class Format { Xyz, Mol, Pdb, Mmcif, Cml, Compact };

// What to take from a file that holds more than one structure (PDB and mmCIF; plain values).
struct ReadOptions {
  // The Nth model in file order, 1-based (not the number on the MODEL record or in
  // pdbx_PDB_model_num, which need not start at 1). Beyond the last model is an error naming how
  // many the file has. Formats without models (XYZ, MOL/SDF, CML) accept only 1.
  int model = 1;
  // false: per atom, the alternate location with the highest occupancy (ties: the first in the
  // file), as Mol* and PyMOL show; atoms without an altloc are always kept. true: every altloc
  // (as Open Babel reads them), for comparing with it.
  bool allAltlocs = false;
};

inline constexpr std::size_t kMaxAtoms = 2'000'000;

struct ReadResult {
  std::optional<Molecule> molecule;  // set on success (then error is empty)
  std::string error;                 // "file:line: what; how to fix"
  // What was read but looks doubtful ("file:line: what was assumed"); the molecule is still set.
  std::vector<std::string> warnings;
};

// Format from the file name (case-insensitive): .xyz; .mol, .sdf, .sd, .mdl; .pdb, .ent; .cif,
// .mmcif; .cml; .jcfmol; PDB and mmCIF also with .gz (.pdb.gz, .ent.gz, .cif.gz, .mmcif.gz).
// std::nullopt for anything else (including other .gz files: readMolecule then says to decompress
// first).
std::optional<Format> formatFromPath(std::string_view path);

// Reads a file (at most 1 GiB), choosing the format by extension. Files without bonds (XYZ,
// mmCIF, PDB without CONECT) get perceived bonds; PDB CONECT bonds are kept for the atoms they
// name. A file with no atoms, more than kMaxAtoms atoms, a non-finite coordinate or any malformed
// record is an error; nothing here throws for bad input (gemmi's exceptions become errors).
ReadResult readMolecule(const std::string& path, const ReadOptions& options = {});

// The same for text in memory; nameForErrors prefixes the error messages (and names the molecule
// when the file carries no name). PDB and mmCIF text may be gzip data (decompressed in memory, at
// most 1 GiB); for the other formats gzip data is an error.
ReadResult readMoleculeText(std::string_view text, Format format, const std::string& nameForErrors,
                            const ReadOptions& options = {});

// Open Babel's distance rule (ConnectTheDots): bond i-j when
// 0.4 A < d < r_cov(i) + r_cov(j) + 0.45 A, on a uniform grid of cell size
// 2 * (largest covalent radius present) + 0.45 A. Unlike Open Babel, no valence pruning; instead
// an atom keeps at most kMaxBondsPerAtom bonds, its nearest ones (a bond needs both ends to keep
// it), so no input gives more than 6 bonds per atom on average. A grid cell holding more than
// maxAtomsPerCell(cell) atoms is matter denser than any molecule (coincident copies, or
// coordinates in the wrong unit): perception stops with an error there, which bounds the work
// per atom and makes the cost linear in the atom count on any input.
struct PerceivedBonds {
  std::vector<Bond> bonds;      // order 1, sorted by (a, b)
  std::size_t closePairs = 0;   // pairs nearer than kMinBondDistance: no bond, a warning
  std::size_t cappedAtoms = 0;  // atoms that had more than kMaxBondsPerAtom candidates
  std::string error;            // set: a cell is too dense; bonds is then empty
};
PerceivedBonds perceiveBonds(const std::vector<Atom>& atoms);
// The same density cap alone: "" or the error. Applied to every file, bonds listed in it or
// not (CML, MOL, PDB with CONECT), so that no format lets a dense cell through to the renderer.
std::string denseCellError(const std::vector<Atom>& atoms);

inline constexpr std::size_t kMaxBondsPerAtom = 12;
// 2.5 times the densest ordinary matter (about 0.2 atoms per cubic angstrom: hydrocarbons,
// diamond), and never fewer than 64 per cell. At the cap, perception costs about 10 us per atom
// on this machine (bench/results/bond_perception.json), 20 s at kMaxAtoms.
inline constexpr double kMaxAtomsPerCubicAngstrom = 0.5;
inline constexpr std::size_t kMinAtomsPerCellCap = 64;

inline constexpr float kBondTolerance = 0.45f;   // angstrom
inline constexpr float kMinBondDistance = 0.4f;  // angstrom

// The sphere the renderer frames: centre of the atoms' axis-aligned box; radius = the largest
// distance from it to an atom centre + the largest atomDisplayRadius of the molecule. One atom
// (or coincident atoms) gives radius = its display radius. All zero for an empty molecule (which
// the readers never return).
struct Bounds {
  float cx, cy, cz, radius;
};
Bounds boundingSphere(const Molecule& molecule);

}  // namespace jcf::molecule
