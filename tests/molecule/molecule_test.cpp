// jcf_molecule against real files from Debian packages, with Open Babel (obabel) as the peer:
// atoms, elements and coordinates must agree with `obabel FILE -oxyz`, bonds with the bond block
// of `obabel FILE -osdf` (parsed here independently of the library).
#include "jcf/molecule/molecule.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "jcf/molecule/elements.hpp"
#include "shell_command.h"

namespace fs = std::filesystem;
using namespace jcf::molecule;

namespace {

const std::string kInstallHint = " (run scripts/install-deps as root to install it)";
const std::string kAvogadro = "/usr/share/avogadro2/molecules/";
const std::string kC60 = kAvogadro + "fullerenes/C60-buckminsterfullerene.cml";
const std::string kAnthracene = kAvogadro + "aromatics/anthracene.cml";
const std::string kPymol = "/usr/share/pymol/test/dat/";
const std::string kBiopython = "/usr/share/doc/python-biopython-doc/Tests/PDB/";

using jcf::molecule::test::Output;
using jcf::molecule::test::run;

bool haveObabel() { return run("command -v obabel").rc == 0; }

#define REQUIRE_OBABEL()                                                                 \
  do {                                                                                   \
    if (!haveObabel()) FAIL() << "obabel (Open Babel) is not installed" << kInstallHint; \
  } while (0)

#define REQUIRE_FILE(path)                                                                  \
  do {                                                                                      \
    if (!fs::exists(path)) FAIL() << "missing Debian data file " << (path) << kInstallHint; \
  } while (0)

fs::path tempDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("jcf_molecule_test_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Removes the converted files after the run.
struct TempDirCleanup : ::testing::Environment {
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(tempDir(), ignored);
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new TempDirCleanup);

struct PeerAtom {
  std::string symbol;
  double x, y, z;
};

// `obabel FILE -oxyz`, parsed here.
std::vector<PeerAtom> obabelAtoms(const std::string& file) {
  const Output out = run("obabel '" + file + "' -oxyz");
  std::istringstream in(out.text);
  std::string line;
  std::vector<PeerAtom> atoms;
  std::size_t count = 0;
  if (!std::getline(in, line)) return atoms;
  count = std::stoul(line);
  std::getline(in, line);
  for (std::size_t i = 0; i < count && std::getline(in, line); ++i) {
    std::istringstream fields(line);
    PeerAtom a;
    fields >> a.symbol >> a.x >> a.y >> a.z;
    atoms.push_back(a);
  }
  return atoms;
}

using BondSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

// The bonds of the first record of `obabel FILE -osdf` (V2000, or V3000 which Open Babel writes
// above 999 atoms), 0-based, a < b.
BondSet obabelBonds(const std::string& file) {
  const Output out = run("obabel '" + file + "' -osdf");
  std::istringstream in(out.text);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line) && line != "$$$$") lines.push_back(line);
  BondSet bonds;
  const auto add = [&](long a, long b) {
    bonds.insert({static_cast<std::uint32_t>(std::min(a, b) - 1),
                  static_cast<std::uint32_t>(std::max(a, b) - 1)});
  };
  if (lines.size() < 4) return bonds;
  if (lines[3].find("V3000") != std::string::npos) {
    bool inBonds = false;
    for (const std::string& l : lines) {
      if (l.find("M  V30 BEGIN BOND") == 0)
        inBonds = true;
      else if (l.find("M  V30 END BOND") == 0)
        inBonds = false;
      else if (inBonds) {
        std::istringstream f(l.substr(6));
        long index = 0, type = 0, a = 0, b = 0;
        f >> index >> type >> a >> b;
        add(a, b);
      }
    }
    return bonds;
  }
  const long atoms = std::stol(lines[3].substr(0, 3));
  const long nb = std::stol(lines[3].substr(3, 3));
  for (long i = 0; i < nb; ++i) {
    const std::string& l = lines[static_cast<std::size_t>(4 + atoms + i)];
    add(std::stol(l.substr(0, 3)), std::stol(l.substr(3, 3)));
  }
  return bonds;
}

BondSet bondSet(const Molecule& m) {
  BondSet s;
  for (const Bond& b : m.bonds) s.insert({b.a, b.b});
  return s;
}

Molecule readOk(const std::string& path) {
  ReadResult r = readMolecule(path);
  EXPECT_TRUE(r.molecule.has_value()) << path << ": " << r.error;
  EXPECT_TRUE(r.error.empty()) << r.error;
  return r.molecule ? *r.molecule : Molecule{};
}

// Compares atoms with obabel and returns (ours only, obabel only) bond counts, printed.
struct Agreement {
  std::size_t ours, peer, onlyOurs, onlyPeer;
};

Agreement crossCheck(const std::string& path) {
  const Molecule m = readOk(path);
  const std::vector<PeerAtom> peer = obabelAtoms(path);
  EXPECT_EQ(m.atoms.size(), peer.size()) << path;
  double maxDev = 0.0;
  for (std::size_t i = 0; i < std::min(m.atoms.size(), peer.size()); ++i) {
    EXPECT_EQ(m.atoms[i].element, elementFromSymbol(peer[i].symbol))
        << path << " atom " << i + 1 << ": obabel says " << peer[i].symbol;
    maxDev = std::max({maxDev, std::fabs(m.atoms[i].x - peer[i].x),
                       std::fabs(m.atoms[i].y - peer[i].y), std::fabs(m.atoms[i].z - peer[i].z)});
  }
  EXPECT_LT(maxDev, 1e-3) << path;
  const BondSet ours = bondSet(m);
  const BondSet theirs = obabelBonds(path);
  Agreement a{ours.size(), theirs.size(), 0, 0};
  for (const auto& b : ours) a.onlyOurs += theirs.count(b) == 0 ? 1 : 0;
  for (const auto& b : theirs) a.onlyPeer += ours.count(b) == 0 ? 1 : 0;
  std::printf(
      "[obabel] %s: %zu atoms (max coord diff %.1e A), bonds %s: ours %zu, obabel %zu, "
      "only ours %zu, only obabel %zu\n",
      fs::path(path).filename().c_str(), m.atoms.size(), maxDev,
      m.bondsFromFile ? "from file" : "perceived", a.ours, a.peer, a.onlyOurs, a.onlyPeer);
  return a;
}

std::string convert(const std::string& in, const std::string& outName) {
  const fs::path out = tempDir() / outName;
  const Output o = run("obabel '" + in + "' -O '" + out.string() + "'");
  EXPECT_EQ(o.rc, 0) << "obabel " << in << " -O " << out;
  return out.string();
}

}  // namespace

TEST(Elements, SymbolsRadiiColours) {
  EXPECT_EQ(elementFromSymbol("CL"), 17);
  EXPECT_EQ(elementFromSymbol("Cl"), 17);
  EXPECT_EQ(elementFromSymbol("cl"), 17);
  EXPECT_EQ(elementFromSymbol("C"), 6);
  EXPECT_EQ(elementFromSymbol("Og"), 118);
  EXPECT_EQ(elementFromSymbol("Qq"), 0);
  EXPECT_EQ(elementFromSymbol(""), 0);
  EXPECT_STREQ(element(6).symbol, "C");
  EXPECT_FLOAT_EQ(element(6).covalentRadius, 0.77f);
  EXPECT_FLOAT_EQ(element(6).vdwRadius, 1.70f);
  EXPECT_FLOAT_EQ(element(8).color[0], 1.0f);
  EXPECT_FLOAT_EQ(atomDisplayRadius(6), 0.425f);
  EXPECT_FLOAT_EQ(atomDisplayRadius(1), 0.30f);
  EXPECT_STREQ(element(200).symbol, "Xx");
  EXPECT_GT(atomDisplayRadius(0), 0.0f);
  for (int z = 0; z <= 118; ++z) {
    const ElementInfo& e = element(static_cast<std::uint8_t>(z));
    EXPECT_GT(e.vdwRadius, 0.0f) << z;
    if (z > 0) {
      EXPECT_EQ(elementFromSymbol(e.symbol), z) << e.symbol;
    }
  }
}

TEST(RealFiles, C60FromCmlMatchesObabel) {
  REQUIRE_OBABEL();
  REQUIRE_FILE(kC60);
  const Molecule m = readOk(kC60);
  EXPECT_EQ(m.atoms.size(), 60u);
  EXPECT_EQ(m.bonds.size(), 90u);
  EXPECT_TRUE(m.bondsFromFile);
  for (const Atom& a : m.atoms) EXPECT_EQ(a.element, 6);
  const Agreement a = crossCheck(kC60);
  EXPECT_EQ(a.onlyOurs + a.onlyPeer, 0u);
  // Every atom 3.55 A from the centre (C60 radius), plus the carbon ball.
  const Bounds b = boundingSphere(m);
  EXPECT_NEAR(b.radius, 3.55f + atomDisplayRadius(6), 0.03f);
}

TEST(RealFiles, AnthraceneFromCmlMatchesObabel) {
  REQUIRE_OBABEL();
  REQUIRE_FILE(kAnthracene);
  const Molecule m = readOk(kAnthracene);
  ASSERT_EQ(m.atoms.size(), 24u);
  EXPECT_EQ(
      std::count_if(m.atoms.begin(), m.atoms.end(), [](const Atom& a) { return a.element == 6; }),
      14);
  EXPECT_EQ(
      std::count_if(m.atoms.begin(), m.atoms.end(), [](const Atom& a) { return a.element == 1; }),
      10);
  EXPECT_EQ(m.bonds.size(), 26u);
  EXPECT_EQ(m.name, "Anthracene");
  const Agreement a = crossCheck(kAnthracene);
  EXPECT_EQ(a.onlyOurs + a.onlyPeer, 0u);
}

// Open Babel's XYZ and MOL of the CML files: the XYZ has no bonds, so perception must recover
// exactly the CML bonds; the MOL keeps them.
TEST(RealFiles, ObabelXyzAndMolOfCmlFiles) {
  REQUIRE_OBABEL();
  for (const std::string& cml : {kC60, kAnthracene}) {
    REQUIRE_FILE(cml);
    const Molecule ref = readOk(cml);
    const std::string stem = fs::path(cml).stem().string();
    const Molecule xyz = readOk(convert(cml, stem + ".xyz"));
    EXPECT_FALSE(xyz.bondsFromFile);
    EXPECT_EQ(bondSet(xyz), bondSet(ref)) << stem << ".xyz perceived bonds";
    const Molecule mol = readOk(convert(cml, stem + ".mol"));
    EXPECT_TRUE(mol.bondsFromFile);
    EXPECT_EQ(bondSet(mol), bondSet(ref)) << stem << ".mol bonds";
    ASSERT_EQ(xyz.atoms.size(), ref.atoms.size());
    ASSERT_EQ(mol.atoms.size(), ref.atoms.size());
    for (std::size_t i = 0; i < ref.atoms.size(); ++i) {
      EXPECT_EQ(xyz.atoms[i].element, ref.atoms[i].element);
      EXPECT_EQ(mol.atoms[i].element, ref.atoms[i].element);
      EXPECT_NEAR(xyz.atoms[i].x, ref.atoms[i].x, 1e-3);
      EXPECT_NEAR(mol.atoms[i].y, ref.atoms[i].y, 1e-3);
    }
    crossCheck(convert(cml, stem + ".sdf"));
  }
}

// Atoms named in CONECT records keep exactly those bonds; the others get perceived bonds (Open
// Babel perceives on top of CONECT too). small02.pdb is CONECT-complete, tiny.pdb and 1tii.pdb
// (5,684 atoms) have CONECT for a few HETATMs only. Agreement is exact for the two small files;
// the large one gets the 2% allowance for Open Babel's valence pruning.
TEST(RealFiles, PdbWithConectMatchesObabel) {
  REQUIRE_OBABEL();
  for (const char* name : {"small02.pdb", "tiny.pdb", "1tii.pdb"}) {
    const std::string path = kPymol + name;
    REQUIRE_FILE(path);
    const Molecule m = readOk(path);
    EXPECT_TRUE(m.bondsFromFile) << name;
    const Agreement a = crossCheck(path);
    const std::size_t allowed = std::string(name) == "1tii.pdb" ? a.peer / 50 : 0;
    EXPECT_LE(a.onlyOurs + a.onlyPeer, allowed) << name;
  }
}

// Without CONECT both sides perceive; Open Babel additionally drops bonds beyond an atom's
// maximum valence, so allow 2% difference in the count.
TEST(RealFiles, PdbWithoutConectPerceivesLikeObabel) {
  REQUIRE_OBABEL();
  for (const char* name : {"pept.pdb", "water.pdb", "il2.pdb"}) {
    const std::string path = kPymol + name;
    REQUIRE_FILE(path);
    const Molecule m = readOk(path);
    EXPECT_FALSE(m.bondsFromFile) << name;
    const Agreement a = crossCheck(path);
    EXPECT_LE(std::abs(static_cast<long>(a.ours) - static_cast<long>(a.peer)),
              static_cast<long>(a.peer / 50))
        << name;
  }
}

// gemmi reads .pdb.gz itself; the same atoms as the decompressed file, which Open Babel checks.
TEST(RealFiles, BiopythonPdb) {
  REQUIRE_OBABEL();
  const std::string gz = kBiopython + "1A8O.pdb.gz";
  REQUIRE_FILE(gz);
  const Molecule compressed = readOk(gz);
  const fs::path plain = tempDir() / "1A8O.pdb";
  ASSERT_EQ(run("gzip -dc '" + gz + "' > '" + plain.string() + "'").rc, 0);
  const Molecule m = readOk(plain.string());
  EXPECT_EQ(m.atoms.size(), 644u);
  ASSERT_EQ(compressed.atoms.size(), m.atoms.size());
  EXPECT_EQ(bondSet(compressed), bondSet(m));
  const Agreement a = crossCheck(plain.string());
  EXPECT_EQ(a.onlyOurs + a.onlyPeer, 0u);  // CONECT covers only the HETATMs
  // A real .ent file without atoms is an error, not an empty molecule.
  const ReadResult none = readMolecule(kBiopython + "d256ba_.ent");
  EXPECT_FALSE(none.molecule);
  EXPECT_NE(none.error.find("no ATOM or HETATM records"), std::string::npos) << none.error;
}

// The mmCIF and the PDB file of one entry give the same atoms (the order of ligands and waters
// can differ: mmCIF keeps them in chains of their own).
TEST(RealFiles, BiopythonMmcifEqualsPdb) {
  for (const char* entry : {"1A8O", "1LCD", "2BEG", "2XHE"}) {
    const std::string cif = kBiopython + entry + ".cif.gz";
    const std::string pdb = kBiopython + entry + ".pdb.gz";
    REQUIRE_FILE(cif);
    Molecule c = readOk(cif);
    Molecule p = readOk(pdb);
    EXPECT_FALSE(c.bondsFromFile) << entry;  // mmCIF: perceived
    const auto byPlace = [](const Atom& l, const Atom& r) {
      return std::tie(l.x, l.y, l.z, l.element) < std::tie(r.x, r.y, r.z, r.element);
    };
    std::sort(c.atoms.begin(), c.atoms.end(), byPlace);
    std::sort(p.atoms.begin(), p.atoms.end(), byPlace);
    ASSERT_EQ(c.atoms.size(), p.atoms.size()) << entry;
    for (std::size_t i = 0; i < c.atoms.size(); ++i) {
      ASSERT_EQ(c.atoms[i].element, p.atoms[i].element) << entry << " atom " << i;
      ASSERT_NEAR(c.atoms[i].x, p.atoms[i].x, 1e-3) << entry << " atom " << i;
      ASSERT_NEAR(c.atoms[i].z, p.atoms[i].z, 1e-3) << entry << " atom " << i;
    }
  }
}

// Models: the Nth in the file, 1-based; beyond the last is an error naming the count.
TEST(RealFiles, ModelSelection) {
  for (const char* name : {"1SSU_mod.pdb", "1SSU_mod.cif"}) {
    const std::string path = kBiopython + name;
    REQUIRE_FILE(path);
    const Molecule first = readOk(path);
    EXPECT_EQ(first.atoms.size(), 2u) << name;
    ReadOptions second;
    second.model = 2;
    const ReadResult r2 = readMolecule(path, second);
    ASSERT_TRUE(r2.molecule) << r2.error;
    EXPECT_EQ(r2.molecule->atoms.size(), 2u);
    EXPECT_NE(r2.molecule->atoms[0].x, first.atoms[0].x) << name;
    ReadOptions third;
    third.model = 3;
    const ReadResult r3 = readMolecule(path, third);
    EXPECT_FALSE(r3.molecule);
    EXPECT_NE(r3.error.find("model 3 requested but the file has 2 models"), std::string::npos)
        << r3.error;
  }
  ReadOptions two;
  two.model = 2;
  EXPECT_NE(readMolecule(kC60, two).error.find("only PDB and mmCIF files have models"),
            std::string::npos);
}

TEST(BadInputs, CorpusGivesLocatedErrors) {
  std::ifstream manifest(std::string(JCF_MOLECULE_BAD_DIR) + "/expected.txt");
  ASSERT_TRUE(manifest) << "missing " << JCF_MOLECULE_BAD_DIR << "/expected.txt";
  std::string line;
  int checked = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    const std::string file = std::string(JCF_MOLECULE_BAD_DIR) + "/" + line.substr(0, tab);
    const std::string expected = line.substr(tab + 1);
    const ReadResult r = readMolecule(file);
    EXPECT_FALSE(r.molecule) << file;
    EXPECT_NE(r.error.find(expected), std::string::npos)
        << file << "\n  expected: " << expected << "\n  got:      " << r.error;
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(BadInputs, Extensions) {
  EXPECT_NE(readMolecule("x.xyz.gz").error.find("gzip: decompress first"), std::string::npos);
  EXPECT_NE(readMolecule("x.pdb.gz").error.find("cannot open"), std::string::npos);
  EXPECT_EQ(formatFromPath("a.PDB.GZ"), Format::Pdb);
  EXPECT_EQ(formatFromPath("a.ent.gz"), Format::Pdb);
  EXPECT_EQ(formatFromPath("a.cif.gz"), Format::Mmcif);
  EXPECT_EQ(formatFromPath("a.mmcif"), Format::Mmcif);
  EXPECT_EQ(formatFromPath("a.sdf.gz"), std::nullopt);
  EXPECT_NE(readMolecule("x.txt").error.find("unknown molecule file extension"), std::string::npos);
  EXPECT_NE(readMolecule("/nonexistent/x.pdb").error.find("cannot open"), std::string::npos);
  EXPECT_EQ(formatFromPath("A.SDF"), Format::Mol);
  EXPECT_EQ(formatFromPath("a.ent"), Format::Pdb);
}

TEST(Text, XyzMultiFrameAndAtomicNumbers) {
  const ReadResult r = readMoleculeText(
      "2\nwater-ish\n8 0 0 0\nH 0.96 0 0\n2\nframe 2\nO 0 0 0\nH 1 0 0\n", Format::Xyz, "mem.xyz");
  ASSERT_TRUE(r.molecule) << r.error;
  EXPECT_EQ(r.molecule->name, "water-ish");
  ASSERT_EQ(r.molecule->atoms.size(), 2u);
  EXPECT_EQ(r.molecule->atoms[0].element, 8);
  ASSERT_EQ(r.molecule->bonds.size(), 1u);
}

TEST(Text, PdbConectOrderAndNames) {
  const std::string pdb =
      "HETATM    1  C1  LIG     1       0.000   0.000   0.000  1.00  0.00\n"
      "HETATM    2  O1  LIG     1       1.200   0.000   0.000  1.00  0.00\n"
      "HETATM    3 CL   LIG     1      -1.700   0.000   0.000  1.00  0.00\n"
      "CONECT    1    2    2    3\n"
      "CONECT    2    1    1\n"
      "END\n";
  const ReadResult r = readMoleculeText(pdb, Format::Pdb, "mem.pdb");
  ASSERT_TRUE(r.molecule) << r.error;
  const Molecule& m = *r.molecule;
  EXPECT_EQ(m.atoms[0].element, 6);
  EXPECT_EQ(m.atoms[1].element, 8);
  EXPECT_EQ(m.atoms[2].element, 17);
  ASSERT_EQ(m.bonds.size(), 2u);
  EXPECT_EQ(m.bonds[0].a, 0u);
  EXPECT_EQ(m.bonds[0].b, 1u);
  EXPECT_EQ(m.bonds[0].order, 2);
  EXPECT_EQ(m.bonds[1].order, 1);
}

// Legacy columns 77-80 (junk, serial spill): the element comes from the atom name, with one
// warning naming the records; the file is never refused.
TEST(Text, PdbLegacyElementsAreInferredWithAWarning) {
  const ReadResult junk =
      readMolecule(std::string(JCF_MOLECULE_SEEDS_DIR) + "/legacy_junk_element.pdb");
  ASSERT_TRUE(junk.molecule) << junk.error;
  EXPECT_EQ(junk.molecule->atoms[1].element, 6);  // " CA " with 'Q9' in 77-78: carbon
  ASSERT_EQ(junk.warnings.size(), 1u);
  EXPECT_NE(junk.warnings[0].find("legacy_junk_element.pdb:2: 1 of 2 records have no element"),
            std::string::npos)
      << junk.warnings[0];
  const std::string pdb =
      "ATOM      1 CH3  ACE     1      -3.811  -0.502   0.471  1.00  0.00      1ACE1839\n"
      "ATOM      2 HH31 ACE     1      -4.164   0.462   0.807  1.00  0.00\n"
      "HETATM    3 CA   CA      2       5.000   0.000   0.000  1.00  0.00\n"
      "HETATM    4  CA  LIG     3       9.000   0.000   0.000  1.00  0.00\n"
      "ATOM      5 1HB  ALA     4      12.000   0.000   0.000  1.00  0.00           H\n";
  const ReadResult r = readMoleculeText(pdb, Format::Pdb, "legacy.pdb");
  ASSERT_TRUE(r.molecule) << r.error;
  const std::vector<Atom>& a = r.molecule->atoms;
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].element, 6);   // AMBER "CH3 ": carbon, not "CH"
  EXPECT_EQ(a[1].element, 1);   // 4-character H name
  EXPECT_EQ(a[2].element, 20);  // HETATM "CA  ": calcium
  EXPECT_EQ(a[3].element, 6);   // HETATM " CA ": carbon
  EXPECT_EQ(a[4].element, 1);   // given in 77-78
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("4 of 5 records"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("lines 1-4"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("columns 79-80 of 1 records are no charge"), std::string::npos)
      << r.warnings[0];
}

// A UTF-8 byte order mark, UTF-8 text in a REMARK and lines longer than gemmi's 120 columns are
// fine; a non-ASCII byte in an ATOM record is an error.
TEST(Text, PdbBomUtf8RemarksAndLongLines) {
  const std::string atom2 =
      "ATOM      2  CA  ALA A   1      11.639   6.071  -5.147  1.00  0.00           C";
  const std::string pdb =
      "\xEF\xBB\xBFHEADER    BOM\nREMARK   1 \xC3\x85ngstr\xC3\xB6m\n"
      "ATOM      1  N   ALA A   1      11.104   6.134  -6.504  1.00  0.00"
      "           N  " +
      std::string(100, 'x') + "\n" + atom2 + "\n";
  const ReadResult r = readMoleculeText(pdb, Format::Pdb, "bom.pdb");
  ASSERT_TRUE(r.molecule) << r.error;
  ASSERT_EQ(r.molecule->atoms.size(), 2u);
  EXPECT_EQ(r.molecule->atoms[1].element, 6);
  EXPECT_TRUE(r.warnings.empty());
  const ReadResult bad = readMoleculeText(atom2 + "\xFF\n", Format::Pdb, "high.pdb");
  EXPECT_NE(bad.error.find("high.pdb:1: non-ASCII byte in column 79"), std::string::npos)
      << bad.error;
}

// Per atom the altloc with the highest occupancy (ties: the first); CONECT to a dropped altloc is
// skipped; allAltlocs keeps every one.
TEST(Text, PdbAltlocsAndConect) {
  const std::string path = std::string(JCF_MOLECULE_SEEDS_DIR) + "/altloc.pdb";
  const ReadResult r = readMolecule(path);
  ASSERT_TRUE(r.molecule) << r.error;
  const std::vector<Atom>& a = r.molecule->atoms;
  ASSERT_EQ(a.size(), 3u);
  EXPECT_FLOAT_EQ(a[1].x, 11.739f);  // B, occupancy 0.60
  EXPECT_TRUE(r.molecule->bondsFromFile);
  ReadOptions all;
  all.allAltlocs = true;
  const ReadResult every = readMolecule(path, all);
  ASSERT_TRUE(every.molecule) << every.error;
  EXPECT_EQ(every.molecule->atoms.size(), 4u);
  const std::string tie =
      "ATOM      1  CA AALA A   1       1.000   0.000   0.000  0.50  0.00           C\n"
      "ATOM      2  CA BALA A   1       2.000   0.000   0.000  0.50  0.00           C\n";
  const ReadResult t = readMoleculeText(tie, Format::Pdb, "tie.pdb");
  ASSERT_TRUE(t.molecule) << t.error;
  ASSERT_EQ(t.molecule->atoms.size(), 1u);
  EXPECT_FLOAT_EQ(t.molecule->atoms[0].x, 1.0f);
}

// gzip data in memory is read for PDB and mmCIF only; bad gzip data is a clear error.
TEST(Text, GzipInMemory) {
  const std::string gz = std::string(JCF_MOLECULE_SEEDS_DIR) + "/1SSU_mod.cif.gz";
  std::ifstream in(gz, std::ios::binary);
  ASSERT_TRUE(in) << gz;
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const ReadResult r = readMoleculeText(data, Format::Mmcif, "mem.cif.gz");
  ASSERT_TRUE(r.molecule) << r.error;
  EXPECT_EQ(r.molecule->atoms.size(), 2u);
  EXPECT_NE(readMoleculeText(data, Format::Xyz, "mem.xyz").error.find("decompress first"),
            std::string::npos);
  EXPECT_NE(readMoleculeText(data.substr(0, data.size() / 2), Format::Mmcif, "half.cif.gz")
                .error.find("half.cif.gz: gzip data is truncated"),
            std::string::npos);
}

TEST(Text, Cml2dAndArrayForm) {
  const ReadResult r = readMoleculeText(
      "<cml><molecule title='t'><atomArray atomID='a1 a2' elementType='C O' x2='0 1.2' "
      "y2='0 0'/><bondArray><bond atomRefs2='a1 a2' order='D'/></bondArray></molecule></cml>",
      Format::Cml, "mem.cml");
  ASSERT_TRUE(r.molecule) << r.error;
  EXPECT_EQ(r.molecule->name, "t");
  ASSERT_EQ(r.molecule->atoms.size(), 2u);
  EXPECT_EQ(r.molecule->atoms[1].z, 0.0f);
  ASSERT_EQ(r.molecule->bonds.size(), 1u);
  EXPECT_EQ(r.molecule->bonds[0].order, 2);
}

TEST(Geometry, SingleAndCoincidentAtoms) {
  Molecule one{"one", {{8, 1.0f, 2.0f, 3.0f}}, {}, false};
  Bounds b = boundingSphere(one);
  EXPECT_FLOAT_EQ(b.cx, 1.0f);
  EXPECT_FLOAT_EQ(b.radius, atomDisplayRadius(8));
  one.atoms.push_back({8, 1.0f, 2.0f, 3.0f});
  EXPECT_FLOAT_EQ(boundingSphere(one).radius, atomDisplayRadius(8));
  const PerceivedBonds coincident = perceiveBonds(one.atoms);
  EXPECT_TRUE(coincident.bonds.empty());  // d < 0.4 A: no bond
  EXPECT_EQ(coincident.closePairs, 1u);
}

// 100,000 carbons on a simple cubic lattice of spacing 1.5 A: every nearest neighbour bonds
// (1.5 < 0.77 + 0.77 + 0.45 = 1.99), no diagonal does (2.12 A).
TEST(Geometry, PerceptionScalesTo100kAtoms) {
  const int nx = 40, ny = 50, nz = 50;
  std::vector<Atom> atoms;
  atoms.reserve(static_cast<std::size_t>(nx * ny * nz));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        atoms.push_back({6, 1.5f * static_cast<float>(i), 1.5f * static_cast<float>(j),
                         1.5f * static_cast<float>(k)});
  const PerceivedBonds perceived = perceiveBonds(atoms);
  ASSERT_TRUE(perceived.error.empty()) << perceived.error;
  const std::vector<Bond>& bonds = perceived.bonds;
  EXPECT_EQ(perceived.cappedAtoms, 0u);
  const std::size_t expected =
      static_cast<std::size_t>((nx - 1) * ny * nz + nx * (ny - 1) * nz + nx * ny * (nz - 1));
  EXPECT_EQ(bonds.size(), expected);
  EXPECT_TRUE(std::is_sorted(bonds.begin(), bonds.end(), [](const Bond& l, const Bond& r) {
    return l.a != r.a ? l.a < r.a : l.b < r.b;
  }));
  for (const Bond& b : bonds) ASSERT_LT(b.a, b.b);
}

// The campaign's inputs: caesium atoms 0.41 A apart (each within bonding distance of thousands)
// and 200,000 coincident atoms. Both are refused at once, naming the dense cube; neither builds
// the quadratic candidate lists that took minutes and gigabytes.
std::vector<Atom> cubicLattice(std::uint8_t element, int side, float spacing) {
  std::vector<Atom> atoms;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k)
        atoms.push_back({element, spacing * static_cast<float>(i), spacing * static_cast<float>(j),
                         spacing * static_cast<float>(k)});
  return atoms;
}

TEST(Geometry, MatterDenserThanAnyMoleculeIsRefused) {
  const PerceivedBonds dense = perceiveBonds(cubicLattice(55, 20, 0.41f));
  EXPECT_TRUE(dense.bonds.empty());
  EXPECT_NE(dense.error.find("atoms lie in one"), std::string::npos) << dense.error;
  EXPECT_NE(dense.error.find("wrong unit"), std::string::npos) << dense.error;

  const std::vector<Atom> coincident(200'000, Atom{6, 1.0f, 2.0f, 3.0f});
  const PerceivedBonds copies = perceiveBonds(coincident);
  EXPECT_NE(copies.error.find("200000 atoms lie in one"), std::string::npos) << copies.error;
  EXPECT_NE(copies.error.find("corner 1.000, 2.000, 3.000"), std::string::npos) << copies.error;
}

// Caesium 2 A apart is dense but under the cap: each atom has about 80 atoms within the Cs-Cs
// cutoff (2 * 2.44 + 0.45 A) and keeps its 12 nearest; no atom exceeds kMaxBondsPerAtom.
TEST(Geometry, BondsPerAtomAreCapped) {
  const std::vector<Atom> atoms = cubicLattice(55, 12, 2.0f);
  const PerceivedBonds perceived = perceiveBonds(atoms);
  ASSERT_TRUE(perceived.error.empty()) << perceived.error;
  EXPECT_GT(perceived.cappedAtoms, atoms.size() / 2);
  std::vector<std::size_t> degree(atoms.size(), 0);
  for (const Bond& b : perceived.bonds) {
    ++degree[b.a];
    ++degree[b.b];
  }
  EXPECT_LE(*std::max_element(degree.begin(), degree.end()), kMaxBondsPerAtom);
  // An interior atom's 6 axis neighbours (2 A) are among its 12 nearest and it among theirs.
  const std::size_t centre = (6 * 12 + 6) * 12 + 6;
  EXPECT_GE(degree[centre], 6u);
}

TEST(Geometry, ReadersReportPerceptionDoubts) {
  const ReadResult duplicate =
      readMoleculeText("3\nwater twice\nO 0 0 0\nO 0 0 0\nH 0.96 0 0\n", Format::Xyz, "w.xyz");
  ASSERT_TRUE(duplicate.molecule) << duplicate.error;
  ASSERT_EQ(duplicate.warnings.size(), 1u);
  EXPECT_NE(duplicate.warnings[0].find("w.xyz: 1 atom pairs are closer than 0.4 A"),
            std::string::npos)
      << duplicate.warnings[0];

  std::string copies = "300\ncopies\n";
  for (int i = 0; i < 300; ++i) copies += "C 1 1 1\n";
  const ReadResult refused = readMoleculeText(copies, Format::Xyz, "c.xyz");
  EXPECT_FALSE(refused.molecule);
  EXPECT_NE(refused.error.find("c.xyz: bonds cannot be perceived: 300 atoms lie in one"),
            std::string::npos)
      << refused.error;
}

// Files that list their own bonds (CML, MOL, PDB with CONECT) skip perception but not the
// density cap: 50,000 coincident atoms in CML ran past 60 s in jcf-render before. (A PDB file
// with CONECT records for only some atoms still has its bonds perceived, and is refused there.)
TEST(Geometry, DenseFilesThatListTheirBondsAreRefused) {
  std::string cml = "<molecule><atomArray>";
  for (int i = 0; i < 50'000; ++i)
    cml += "<atom id=\"a" + std::to_string(i) + "\" elementType=\"C\" x3=\"1\" y3=\"1\" z3=\"1\"/>";
  cml += "</atomArray><bondArray><bond atomRefs2=\"a0 a1\" order=\"1\"/></bondArray></molecule>";
  const ReadResult refused = readMoleculeText(cml, Format::Cml, "c.cml");
  EXPECT_FALSE(refused.molecule);
  EXPECT_NE(refused.error.find("c.cml: 50000 atoms lie in one"), std::string::npos)
      << refused.error;

  std::string pdb;
  for (int i = 1; i <= 300; ++i) {
    char line[82];
    std::snprintf(line, sizeof line,
                  "HETATM%5d  C   UNL     1       1.000   1.000   1.000  1.00  0.00           C\n",
                  i);
    pdb += line;
  }
  pdb += "CONECT    1    2\nEND\n";
  const ReadResult conect = readMoleculeText(pdb, Format::Pdb, "c.pdb");
  EXPECT_FALSE(conect.molecule);
  EXPECT_NE(conect.error.find("300 atoms lie in one"), std::string::npos) << conect.error;
}
