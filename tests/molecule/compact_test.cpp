// The compact form (.jcfmol) that `jcfc serve` hands its page: every real file the native
// readers parse comes back identical through it, and every way its bytes can be wrong is a
// located error, never a molecule that breaks the renderer's invariants.
#include "jcf/molecule/compact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace jcf::molecule;

std::string asText(const std::vector<std::uint8_t>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

ReadResult readCompactText(const std::string& bytes) {
  return readMoleculeText(bytes, Format::Compact, "m.jcfmol");
}

void expectSame(const Molecule& a, const Molecule& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.bondsFromFile, b.bondsFromFile);
  ASSERT_EQ(a.atoms.size(), b.atoms.size());
  for (std::size_t i = 0; i < a.atoms.size(); ++i) {
    EXPECT_EQ(a.atoms[i].element, b.atoms[i].element);
    EXPECT_EQ(std::memcmp(&a.atoms[i].x, &b.atoms[i].x, sizeof(float) * 3), 0) << "atom " << i;
  }
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  for (std::size_t i = 0; i < a.bonds.size(); ++i) {
    EXPECT_EQ(a.bonds[i].a, b.bonds[i].a);
    EXPECT_EQ(a.bonds[i].b, b.bonds[i].b);
    EXPECT_EQ(a.bonds[i].order, b.bonds[i].order);
  }
}

Molecule water() {
  return {"water",
          {{8, 0, 0, 0}, {1, 0.96f, 0, 0}, {1, -0.24f, 0.93f, 0}},
          {{0, 1, 1}, {0, 2, 1}},
          true};
}

TEST(Compact, RealFilesComeBackIdentical) {
  for (const std::string path :
       {"/usr/share/avogadro2/molecules/aromatics/anthracene.cml",
        "/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml",
        "/usr/share/pymol/test/dat/pept.pdb",
        "/usr/share/doc/python-biopython-doc/Tests/PDB/1A8O.cif.gz"}) {
    const ReadResult native = readMolecule(path);
    ASSERT_TRUE(native.molecule) << native.error;
    const ReadResult back = readCompactText(asText(encodeCompact(*native.molecule)));
    ASSERT_TRUE(back.molecule) << path << ": " << back.error;
    expectSame(*native.molecule, *back.molecule);
  }
}

TEST(Compact, ExtensionNamesTheFormat) {
  EXPECT_EQ(formatFromPath("molecule/0/anthracene.cml.jcfmol"), Format::Compact);
  EXPECT_EQ(formatFromPath("A.JCFMOL"), Format::Compact);
}

TEST(Compact, PerceivedBondsAreNotPerceivedAgain) {
  Molecule m = water();
  m.bondsFromFile = false;
  m.bonds = {{0, 1, 1}};  // what a writer perceived is kept, even where perception differs
  const ReadResult back = readCompactText(asText(encodeCompact(m)));
  ASSERT_TRUE(back.molecule) << back.error;
  EXPECT_EQ(back.molecule->bonds.size(), 1u);
  EXPECT_FALSE(back.molecule->bondsFromFile);
}

// Each corruption of a valid encoding and the words its error must contain.
TEST(Compact, EveryCorruptionIsALocatedError) {
  const std::string good = asText(encodeCompact(water()));
  const std::size_t atoms = 6 + 2 + 4 + 4 + 1 + 3 + 4 + 5;  // the first atom's offset
  const std::size_t bonds = atoms + 3 * 13;
  auto with = [&](std::size_t at, std::vector<std::uint8_t> bytes) {
    std::string s = good;
    for (std::size_t i = 0; i < bytes.size(); ++i) s[at + i] = static_cast<char>(bytes[i]);
    return s;
  };
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<std::uint8_t> infBytes(4);
  std::memcpy(infBytes.data(), &inf, 4);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "no JCFMOL header"},
      {"JCFMOX" + good.substr(6), "no JCFMOL header"},
      {with(6, {2, 0}), "version 2; this reader reads version 1"},
      {with(8, {0, 0, 0, 0}), "no atoms"},
      {with(8, {0xff, 0xff, 0xff, 0xff}), "more than 2000000"},
      {with(16, {2}), "malformed header"},
      {with(17, {1}), "malformed header"},
      {with(20, {0xff, 0xff, 0, 0}), "name longer than 4096"},
      {good.substr(0, good.size() - 1), "bytes where the header announces"},
      {good + "x", "bytes where the header announces"},
      {with(atoms, {119}), "atom 0 has atomic number 119"},
      {with(atoms + 1, infBytes), "atom 0 has a non-finite coordinate"},
      {with(bonds, {3}), "bond 0 joins atoms 3 and 1 of 3"},
      {with(bonds + 4, {7}), "bond 0 joins atoms 0 and 7 of 3"},
      {with(bonds + 9 + 4, {1}), "bond 1 is out of order or repeated"},
      {with(bonds + 8, {5}), "bond 0 has order 5"},
  };
  for (const auto& [bytes, words] : cases) {
    const ReadResult r = readCompactText(bytes);
    EXPECT_FALSE(r.molecule) << words;
    EXPECT_NE(r.error.find("m.jcfmol: "), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(words), std::string::npos) << "wanted '" << words << "' in " << r.error;
  }
}

TEST(Compact, ALongNameIsCut) {
  Molecule m = water();
  m.name = std::string(10000, 'n');
  const ReadResult back = readCompactText(asText(encodeCompact(m)));
  ASSERT_TRUE(back.molecule) << back.error;
  EXPECT_EQ(back.molecule->name.size(), kMaxCompactNameBytes);
}

}  // namespace
