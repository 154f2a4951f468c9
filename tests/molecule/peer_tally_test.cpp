// Peer tally: every PDB and mmCIF file of python-biopython-doc's Tests/PDB (plain and .gz) and
// every PDB file of pymol-data, read by jcf_molecule (gemmi) and by Open Babel (`obabel -ipdb` /
// `-immcif ... -osdf`, .gz decompressed to a temporary folder first), compared on atom count,
// elements, coordinates (1e-3 A) and bonds. Prints one line per file and a tally; fails when a
// file is unread or differs without a documented reason in kDocumented below.
//
// Policies, made to match Open Babel's for the comparison:
// - Open Babel keeps every alternate location, so ours is read with ReadOptions::allAltlocs; the
//   default read (one altloc per atom) is checked to be a subset of it.
// - Open Babel's PDB reader gives one molecule per MODEL (its first is compared with our model
//   1); its mmCIF reader merges all models into one molecule, so there our models are read one
//   by one and model 1 must be a subset of its atoms, the sum of all our models its atom count;
//   bonds are not compared there (it bonds the superposed models to each other).
// - Bonds: both sides perceive with the same distance rule (PDB CONECT bonds kept), but Open
//   Babel then deletes bonds beyond an atom's maximum valence and we do not (geometry.cpp); a
//   file matches when the symmetric difference of the bond sets is at most 2% of Open Babel's.
// Atoms are paired by coordinates, not by order (gemmi groups atoms by residue).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "jcf/molecule/elements.hpp"
#include "jcf/molecule/molecule.hpp"
#include "shell_command.h"

namespace fs = std::filesystem;
using namespace jcf::molecule;

namespace {

const fs::path kBiopython = "/usr/share/doc/python-biopython-doc/Tests/PDB";
const fs::path kPymol = "/usr/share/pymol/test/dat";
constexpr int kObabelSeconds = 15;

// Files whose comparison cannot be exact: the difference the tally must show (a substring of its
// verdict; anything else is still a failure) and why (measured; see docs/runtime.md).
struct Documented {
  const char* verdict;
  const char* why;
};
const std::map<std::string, Documented> kDocumented = {
    {"1A8O.cif.gz",
     {"element differences (first: Se vs obabel Xx",
      "Open Babel's mmCIF reader gives Xx for type_symbol SE (selenomethionine); gemmi reads Se, "
      "as its PDB reader does for 1A8O.pdb.gz, which matches exactly"}},
    {"1LCD.cif.gz",
     {"element differences (first: Na vs obabel Xx",
      "Open Babel's mmCIF reader gives Xx for type_symbol NA (sodium ion); gemmi reads Na"}},
    {"1AS5.cif.gz",
     {"obabel timed out",
      "Open Babel's mmCIF reader merges the 14 NMR models into one molecule and perceives bonds "
      "across the superposed copies: more than 15 s (about 25 s measured)"}},
    {"2BEG.cif.gz",
     {"obabel timed out",
      "Open Babel's mmCIF reader merges the 10 NMR models into one molecule: more than 100 s "
      "measured; our model 1 equals our 2BEG.pdb.gz, which matches Open Babel exactly"}},
    {"a_structure.pdb.gz",
     {"obabel read no atoms",
      "Biopython's deliberately broken file (bare MODEL record, duplicate atoms, serial "
      "overflow): Open Babel reads no molecule; we read model 1 (9 atoms, up to ENDMDL)"}},
    {"helix_amber.pdb",
     {"element differences (first: C vs obabel Ca",
      "AMBER file with left-justified names and no element columns: Open Babel takes ATOM 'CA  ' "
      "of every residue for calcium (and then bonds differ around them); we read alpha carbons "
      "(ATOM records hold one-letter elements)"}},
    {"odd01.pdb",
     {"element differences (first: Ca vs obabel C",
      "PyMOL's test of the name rule: HETATM 'CA  ' (left-justified) is calcium by the PDB "
      "convention, ' CA ' carbon; Open Babel reads both as carbon"}},
    {"odd02.pdb",
     {"element differences (first: H vs obabel Hg",
      "atom name 'Hg13' of VAL is the hydrogen HG13 written in mixed case; Open Babel reads "
      "mercury"}},
};

using jcf::molecule::test::Output;
using jcf::molecule::test::run;

struct PeerAtom {
  std::uint8_t element;
  double x, y, z;
};

struct Peer {
  std::vector<PeerAtom> atoms;
  std::set<std::pair<std::uint32_t, std::uint32_t>> bonds;
  bool timedOut = false;
};

// The first record of an SDF (V2000, or V3000 that Open Babel writes above 999 atoms).
Peer parseSdf(const std::string& text) {
  Peer peer;
  std::istringstream in(text);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line) && line != "$$$$") lines.push_back(line);
  if (lines.size() < 4) return peer;
  const auto addBond = [&](long a, long b) {
    if (a < 1 || b < 1) return;
    peer.bonds.insert({static_cast<std::uint32_t>(std::min(a, b) - 1),
                       static_cast<std::uint32_t>(std::max(a, b) - 1)});
  };
  if (lines[3].find("V3000") != std::string::npos) {
    enum { None, Atoms, Bonds } block = None;
    for (const std::string& l : lines) {
      if (l.rfind("M  V30 BEGIN ATOM", 0) == 0) {
        block = Atoms;
      } else if (l.rfind("M  V30 BEGIN BOND", 0) == 0) {
        block = Bonds;
      } else if (l.rfind("M  V30 END", 0) == 0) {
        block = None;
      } else if (block != None && l.size() > 6) {
        std::istringstream f(l.substr(6));
        if (block == Atoms) {
          long index = 0;
          std::string symbol;
          PeerAtom a{};
          f >> index >> symbol >> a.x >> a.y >> a.z;
          a.element = elementFromSymbol(symbol);
          peer.atoms.push_back(a);
        } else {
          long index = 0, type = 0, a = 0, b = 0;
          f >> index >> type >> a >> b;
          addBond(a, b);
        }
      }
    }
    return peer;
  }
  const long atoms = std::stol(lines[3].substr(0, 3));
  const long bonds = std::stol(lines[3].substr(3, 3));
  for (long i = 0; i < atoms && 4 + i < static_cast<long>(lines.size()); ++i) {
    std::istringstream f(lines[static_cast<std::size_t>(4 + i)]);
    PeerAtom a{};
    std::string symbol;
    f >> a.x >> a.y >> a.z >> symbol;
    a.element = elementFromSymbol(symbol);
    peer.atoms.push_back(a);
  }
  for (long i = 0; i < bonds && 4 + atoms + i < static_cast<long>(lines.size()); ++i) {
    const std::string& l = lines[static_cast<std::size_t>(4 + atoms + i)];
    addBond(std::stol(l.substr(0, 3)), std::stol(l.substr(3, 3)));
  }
  return peer;
}

using Key = std::tuple<long long, long long, long long>;
Key keyOf(double x, double y, double z) {
  return {std::llround(x * 1000.0), std::llround(y * 1000.0), std::llround(z * 1000.0)};
}

struct Tally {
  std::string file;
  bool matched = false;
  bool readByUs = false;
  std::string verdict;  // what differs, or "match"
  std::string detail;   // the figures
};

bool isStructureFile(const fs::path& p) {
  std::string name = p.filename().string();
  if (name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0) name.resize(name.size() - 3);
  for (const char* ext : {".pdb", ".ent", ".cif", ".mmcif"}) {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) {
      return true;
    }
  }
  return false;
}

Tally compare(const fs::path& path, const fs::path& tmp) {
  Tally t;
  t.file = path.filename().string();
  const std::string name = t.file;
  const bool gz = name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0;
  const bool cif = *formatFromPath(name) == Format::Mmcif;
  std::string peerInput = path.string();
  if (gz) {
    peerInput = (tmp / name.substr(0, name.size() - 3)).string();
    if (run("gzip -dc '" + path.string() + "' > '" + peerInput + "'").rc != 0) {
      t.verdict = "cannot decompress for obabel";
      return t;
    }
  }
  const Output o = run("timeout " + std::to_string(kObabelSeconds) + " obabel -i" +
                       (cif ? "mmcif" : "pdb") + " '" + peerInput + "' -osdf");
  Peer peer = o.rc == 124 ? Peer{} : parseSdf(o.text);
  peer.timedOut = o.rc == 124;

  ReadOptions all;
  all.allAltlocs = true;
  const ReadResult ours = readMolecule(path.string(), all);
  if (!ours.molecule) {
    if (peer.atoms.empty() && !peer.timedOut) {
      t.matched = true;
      t.verdict = "match (no atoms: both refuse)";
      t.detail = ours.error;
    } else {
      t.verdict = "unread by us";
      t.detail = ours.error;
    }
    return t;
  }
  t.readByUs = true;
  const Molecule& m = *ours.molecule;
  // The default policy (one altloc per atom) must pick from the same atoms.
  const ReadResult one = readMolecule(path.string());
  std::set<Key> allKeys;
  for (const Atom& a : m.atoms) allKeys.insert(keyOf(a.x, a.y, a.z));
  std::size_t notInAll = 0;
  for (const Atom& a : one.molecule ? one.molecule->atoms : std::vector<Atom>{}) {
    notInAll += allKeys.count(keyOf(a.x, a.y, a.z)) == 0;
  }
  const std::size_t defaultAtoms = one.molecule ? one.molecule->atoms.size() : 0;
  if (peer.timedOut) {
    t.verdict = "obabel timed out (" + std::to_string(kObabelSeconds) + " s)";
    t.detail = std::to_string(m.atoms.size()) + " atoms ours";
    return t;
  }
  if (peer.atoms.empty()) {
    t.verdict = "obabel read no atoms";
    t.detail = std::to_string(m.atoms.size()) + " atoms ours";
    return t;
  }
  // Our models, one by one (Open Babel's mmCIF reader merges them).
  std::size_t models = 1, allModelAtoms = m.atoms.size();
  if (cif) {
    for (int k = 2;; ++k) {
      ReadOptions next = all;
      next.model = k;
      const ReadResult r = readMolecule(path.string(), next);
      if (!r.molecule) break;
      ++models;
      allModelAtoms += r.molecule->atoms.size();
    }
  }
  const bool merged = cif && models > 1;

  std::multimap<Key, std::uint32_t> peerByKey;
  for (std::uint32_t i = 0; i < peer.atoms.size(); ++i) {
    peerByKey.insert({keyOf(peer.atoms[i].x, peer.atoms[i].y, peer.atoms[i].z), i});
  }
  std::vector<std::int64_t> toPeer(m.atoms.size(), -1);
  std::vector<bool> used(peer.atoms.size(), false);
  std::size_t unpaired = 0, elementDiffs = 0;
  std::string firstElementDiff;
  double maxDev = 0.0;
  for (std::uint32_t i = 0; i < m.atoms.size(); ++i) {
    const Atom& a = m.atoms[i];
    const Key k = keyOf(a.x, a.y, a.z);
    // The key's cell and its neighbours, for values that round differently.
    for (long long dx = -1; dx <= 1 && toPeer[i] < 0; ++dx)
      for (long long dy = -1; dy <= 1 && toPeer[i] < 0; ++dy)
        for (long long dz = -1; dz <= 1 && toPeer[i] < 0; ++dz) {
          const Key n{std::get<0>(k) + dx, std::get<1>(k) + dy, std::get<2>(k) + dz};
          auto [lo, hi] = peerByKey.equal_range(n);
          for (auto it = lo; it != hi; ++it) {
            const PeerAtom& p = peer.atoms[it->second];
            const double dev =
                std::max({std::fabs(a.x - p.x), std::fabs(a.y - p.y), std::fabs(a.z - p.z)});
            if (!used[it->second] && dev <= 1e-3) {
              used[it->second] = true;
              toPeer[i] = it->second;
              maxDev = std::max(maxDev, dev);
              break;
            }
          }
        }
    if (toPeer[i] < 0) {
      ++unpaired;
      continue;
    }
    const std::uint8_t pe = peer.atoms[static_cast<std::size_t>(toPeer[i])].element;
    if (pe != a.element) {
      if (elementDiffs++ == 0) {
        firstElementDiff = std::string(element(a.element).symbol) + " vs obabel " +
                           element(pe).symbol + " at atom " + std::to_string(i + 1);
      }
    }
  }
  char figures[512];
  std::snprintf(
      figures, sizeof figures,
      "atoms ours %zu (default altloc policy %zu, %zu models), obabel %zu; max dev %.1e A",
      m.atoms.size(), defaultAtoms, models, peer.atoms.size(), maxDev);
  t.detail = figures;
  const std::size_t expectedPeer = merged ? allModelAtoms : m.atoms.size();
  std::vector<std::string> problems;
  if (notInAll)
    problems.push_back(std::to_string(notInAll) +
                       " default-policy atoms not in the all-altloc read");
  if (peer.atoms.size() != expectedPeer) {
    problems.push_back("atom count " + std::to_string(expectedPeer) + " vs obabel " +
                       std::to_string(peer.atoms.size()));
  }
  if (unpaired)
    problems.push_back(std::to_string(unpaired) + " atoms without an obabel atom within 1e-3 A");
  if (elementDiffs) {
    problems.push_back(std::to_string(elementDiffs) +
                       " element differences (first: " + firstElementDiff + ")");
  }
  if (!merged) {
    // Altloc sites: the atoms within 2.2 A (longer than any perceived bond between common
    // elements) of an alternate location the default policy drops. There both sides bond the
    // conformers to each other and Open Babel then prunes by valence; bonds touching them are
    // counted apart.
    std::multiset<Key> kept;
    for (const Atom& a : one.molecule ? one.molecule->atoms : std::vector<Atom>{}) {
      kept.insert(keyOf(a.x, a.y, a.z));
    }
    std::vector<const Atom*> dropped;
    for (const Atom& a : m.atoms) {
      const auto it = kept.find(keyOf(a.x, a.y, a.z));
      if (it == kept.end()) {
        dropped.push_back(&a);
      } else {
        kept.erase(it);
      }
    }
    std::vector<bool> atSite(peer.atoms.size(), false);
    for (std::uint32_t i = 0; i < m.atoms.size(); ++i) {
      if (toPeer[i] < 0) continue;
      for (const Atom* d : dropped) {
        const double dx = m.atoms[i].x - d->x, dy = m.atoms[i].y - d->y, dz = m.atoms[i].z - d->z;
        if (dx * dx + dy * dy + dz * dz < 2.2 * 2.2) {
          atSite[static_cast<std::size_t>(toPeer[i])] = true;
          break;
        }
      }
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> ourBonds;
    for (const Bond& b : m.bonds) {
      if (toPeer[b.a] < 0 || toPeer[b.b] < 0) continue;
      const auto pa = static_cast<std::uint32_t>(toPeer[b.a]);
      const auto pb = static_cast<std::uint32_t>(toPeer[b.b]);
      ourBonds.insert({std::min(pa, pb), std::max(pa, pb)});
    }
    std::size_t onlyOurs = 0, onlyPeer = 0, siteOnlyOurs = 0, siteOnlyPeer = 0, outside = 0;
    const auto site = [&](const std::pair<std::uint32_t, std::uint32_t>& b) {
      return atSite[b.first] || atSite[b.second];
    };
    for (const auto& b : ourBonds) {
      if (peer.bonds.count(b) == 0) ++(site(b) ? siteOnlyOurs : onlyOurs);
    }
    for (const auto& b : peer.bonds) {
      outside += !site(b);
      if (ourBonds.count(b) == 0) ++(site(b) ? siteOnlyPeer : onlyPeer);
    }
    char bonds[320];
    std::snprintf(bonds, sizeof bonds,
                  "; bonds (%s) ours %zu, obabel %zu; away from altloc sites only ours %zu, only "
                  "obabel %zu; at altloc sites only ours %zu, only obabel %zu",
                  m.bondsFromFile ? "CONECT + perceived" : "perceived", m.bonds.size(),
                  peer.bonds.size(), onlyOurs, onlyPeer, siteOnlyOurs, siteOnlyPeer);
    t.detail += bonds;
    if (onlyOurs + onlyPeer > outside / 50) {
      problems.push_back("bonds away from altloc sites differ by more than 2%");
    }
  } else {
    t.detail += "; bonds not compared (obabel merges the models)";
  }
  if (problems.empty()) {
    t.matched = true;
    t.verdict = merged ? "match (model 1 within obabel's merged models)" : "match";
  } else {
    for (const std::string& p : problems) t.verdict += (t.verdict.empty() ? "" : "; ") + p;
  }
  return t;
}

}  // namespace

TEST(MoleculePeerTally, EveryBiopythonAndPymolStructureAgainstObabel) {
  if (run("command -v obabel").rc != 0) {
    FAIL() << "obabel (Open Babel) is not installed (run scripts/install-deps as root)";
  }
  std::vector<fs::path> files;
  for (const fs::path& dir : {kBiopython, kPymol}) {
    if (!fs::is_directory(dir)) FAIL() << "missing " << dir << " (run scripts/install-deps)";
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && isStructureFile(e.path())) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 35u);
  const fs::path tmp = fs::temp_directory_path() / ("jcf_peer_tally_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  std::vector<Tally> tallies(files.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  const unsigned threads = std::max(2u, std::min(4u, std::thread::hardware_concurrency()));
  for (unsigned w = 0; w < threads; ++w) {
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < files.size();) tallies[i] = compare(files[i], tmp);
    });
  }
  for (std::thread& w : workers) w.join();
  std::error_code ignored;
  fs::remove_all(tmp, ignored);

  std::size_t matched = 0, documented = 0, read = 0;
  std::vector<std::string> failures;
  for (const Tally& t : tallies) {
    read += t.readByUs;
    const auto doc = kDocumented.find(t.file);
    std::printf("[tally] %-22s %s\n        %s\n", t.file.c_str(), t.verdict.c_str(),
                t.detail.c_str());
    if (t.matched) {
      ++matched;
      if (doc != kDocumented.end()) std::printf("        (documented reason no longer needed)\n");
    } else if (doc != kDocumented.end() &&
               t.verdict.find(doc->second.verdict) != std::string::npos) {
      ++documented;
      std::printf("        documented: %s\n", doc->second.why);
    } else {
      failures.push_back(t.file + ": " + t.verdict);
    }
  }
  std::printf(
      "[tally] %zu files: %zu read by us, %zu match Open Babel, %zu differ for a documented "
      "reason, %zu undocumented\n",
      tallies.size(), read, matched, documented, failures.size());
  for (const std::string& f : failures) ADD_FAILURE() << "undocumented difference: " << f;
}
