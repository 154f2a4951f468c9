// Bond perception by distance on a uniform grid, bounded on any input: a density cap per cell
// and at most kMaxBondsPerAtom bonds per atom.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_map>
#include <utility>

#include "jcf/molecule/elements.hpp"
#include "jcf/molecule/molecule.hpp"

namespace jcf::molecule {
namespace {

constexpr int kCellBits = 21;
constexpr std::uint64_t kCellMask = (std::uint64_t{1} << kCellBits) - 1;
// Cell coordinates are clamped so that far-flung atoms share edge cells (still correct: every
// pair in neighbouring cells is distance-checked; the density cap still bounds the work).
constexpr std::int64_t kMaxCell = (std::int64_t{1} << kCellBits) - 2;

std::uint64_t cellKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return static_cast<std::uint64_t>(ix) << (2 * kCellBits) |
         static_cast<std::uint64_t>(iy) << kCellBits | static_cast<std::uint64_t>(iz);
}

struct Grid {
  double cell = 0.0;
  double lo[3] = {0.0, 0.0, 0.0};
  std::vector<std::uint64_t> keys;    // per atom
  std::vector<std::uint32_t> sorted;  // atom indices ordered by (key, index)
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells;  // [begin, end)
};

Grid buildGrid(const std::vector<Atom>& atoms) {
  Grid grid;
  float maxCov = 0.0f;
  grid.lo[0] = atoms[0].x;
  grid.lo[1] = atoms[0].y;
  grid.lo[2] = atoms[0].z;
  for (const Atom& a : atoms) {
    maxCov = std::max(maxCov, element(a.element).covalentRadius);
    grid.lo[0] = std::min<double>(grid.lo[0], a.x);
    grid.lo[1] = std::min<double>(grid.lo[1], a.y);
    grid.lo[2] = std::min<double>(grid.lo[2], a.z);
  }
  grid.cell = 2.0 * maxCov + kBondTolerance;
  const auto cellOf = [&](float v, int axis) {
    const double c = std::floor((static_cast<double>(v) - grid.lo[axis]) / grid.cell);
    return static_cast<std::int64_t>(std::clamp(c, 0.0, static_cast<double>(kMaxCell))) + 1;
  };
  const std::size_t n = atoms.size();
  grid.keys.resize(n);
  grid.sorted.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    grid.keys[i] = cellKey(cellOf(atoms[i].x, 0), cellOf(atoms[i].y, 1), cellOf(atoms[i].z, 2));
    grid.sorted[i] = static_cast<std::uint32_t>(i);
  }
  std::sort(grid.sorted.begin(), grid.sorted.end(), [&](std::uint32_t l, std::uint32_t r) {
    return grid.keys[l] != grid.keys[r] ? grid.keys[l] < grid.keys[r] : l < r;
  });
  grid.cells.reserve(n);
  for (std::size_t s = 0; s < n;) {
    std::size_t e = s;
    while (e < n && grid.keys[grid.sorted[e]] == grid.keys[grid.sorted[s]]) ++e;
    grid.cells.emplace(grid.keys[grid.sorted[s]], std::make_pair(static_cast<std::uint32_t>(s),
                                                                 static_cast<std::uint32_t>(e)));
    s = e;
  }
  return grid;
}

std::size_t maxAtomsPerCell(double cell) {
  const double cap = std::ceil(kMaxAtomsPerCubicAngstrom * cell * cell * cell);
  return std::max(kMinAtomsPerCellCap, static_cast<std::size_t>(cap));
}

// The densest cell, when it holds more atoms than the cap allows: "N atoms within ...".
std::string densityError(const Grid& grid) {
  const std::size_t cap = maxAtomsPerCell(grid.cell);
  std::size_t most = 0;
  std::uint64_t densest = 0;
  for (const auto& [key, range] : grid.cells) {
    const std::size_t count = range.second - range.first;
    if (count > most || (count == most && key < densest)) {
      most = count;
      densest = key;
    }
  }
  if (most <= cap) return {};
  const auto corner = [&](int shift, int axis) {
    const auto index = static_cast<double>((densest >> shift) & kCellMask) - 1.0;
    return grid.lo[axis] + index * grid.cell;
  };
  char text[320];
  std::snprintf(text, sizeof text,
                "%zu atoms lie in one %.2f A cube (corner %.3f, %.3f, %.3f), more than the %zu "
                "any molecule packs there: coincident copies or coordinates in the wrong unit? "
                "Remove the duplicates or convert the coordinates to angstrom",
                most, grid.cell, corner(2 * kCellBits, 0), corner(kCellBits, 1), corner(0, 2), cap);
  return text;
}

struct Candidate {
  double d2;
  std::uint32_t atom;
  bool operator<(const Candidate& o) const { return d2 != o.d2 ? d2 < o.d2 : atom < o.atom; }
};

// Every atom's bonding candidates, nearest first, at most kMaxBondsPerAtom each (CSR layout).
struct Neighbours {
  std::vector<std::uint32_t> offsets;  // n + 1
  std::vector<std::uint32_t> atoms;
};

Neighbours nearestCandidates(const std::vector<Atom>& atoms, const Grid& grid,
                             PerceivedBonds& out) {
  const double minD2 = static_cast<double>(kMinBondDistance) * kMinBondDistance;
  const std::size_t n = atoms.size();
  Neighbours result;
  result.offsets.reserve(n + 1);
  result.offsets.push_back(0);
  std::vector<Candidate> found;
  for (std::size_t i = 0; i < n; ++i) {
    const Atom& ai = atoms[i];
    const double ri = element(ai.element).covalentRadius;
    const auto ix = static_cast<std::int64_t>(grid.keys[i] >> (2 * kCellBits));
    const auto iy = static_cast<std::int64_t>((grid.keys[i] >> kCellBits) & kCellMask);
    const auto iz = static_cast<std::int64_t>(grid.keys[i] & kCellMask);
    found.clear();
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.cells.find(cellKey(ix + dx, iy + dy, iz + dz));
          if (it == grid.cells.end()) continue;
          for (std::uint32_t s = it->second.first; s < it->second.second; ++s) {
            const std::uint32_t j = grid.sorted[s];
            if (j == i) continue;
            const Atom& aj = atoms[j];
            const double ddx = static_cast<double>(ai.x) - aj.x;
            const double ddy = static_cast<double>(ai.y) - aj.y;
            const double ddz = static_cast<double>(ai.z) - aj.z;
            const double d2 = ddx * ddx + ddy * ddy + ddz * ddz;
            if (d2 <= minD2) {
              if (j > i) ++out.closePairs;
              continue;
            }
            const double cutoff = ri + element(aj.element).covalentRadius + kBondTolerance;
            if (d2 < cutoff * cutoff) found.push_back({d2, j});
          }
        }
      }
    }
    if (found.size() > kMaxBondsPerAtom) {
      ++out.cappedAtoms;
      std::nth_element(found.begin(), found.begin() + kMaxBondsPerAtom, found.end());
      found.resize(kMaxBondsPerAtom);
    }
    for (const Candidate& c : found) result.atoms.push_back(c.atom);
    result.offsets.push_back(static_cast<std::uint32_t>(result.atoms.size()));
  }
  return result;
}

bool lists(const Neighbours& neighbours, std::uint32_t atom, std::uint32_t other) {
  const auto begin = neighbours.atoms.begin() + neighbours.offsets[atom];
  const auto end = neighbours.atoms.begin() + neighbours.offsets[atom + 1];
  return std::find(begin, end, other) != end;
}

}  // namespace

std::string denseCellError(const std::vector<Atom>& atoms) {
  return atoms.size() < 2 ? std::string() : densityError(buildGrid(atoms));
}

PerceivedBonds perceiveBonds(const std::vector<Atom>& atoms) {
  PerceivedBonds out;
  if (atoms.size() < 2) return out;
  const Grid grid = buildGrid(atoms);
  out.error = densityError(grid);
  if (!out.error.empty()) return out;
  const Neighbours neighbours = nearestCandidates(atoms, grid, out);
  std::vector<std::uint32_t> partners;
  for (std::uint32_t i = 0; i + 1 < neighbours.offsets.size(); ++i) {
    partners.clear();
    for (std::uint32_t s = neighbours.offsets[i]; s < neighbours.offsets[i + 1]; ++s) {
      const std::uint32_t j = neighbours.atoms[s];
      if (j > i && lists(neighbours, j, i)) partners.push_back(j);
    }
    std::sort(partners.begin(), partners.end());
    for (const std::uint32_t j : partners) out.bonds.push_back(Bond{i, j, 1});
  }
  return out;
}

}  // namespace jcf::molecule
