// Bond perception on a uniform grid and the bounding sphere.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "jcf/molecule/elements.hpp"
#include "jcf/molecule/molecule.hpp"

namespace jcf::molecule {

std::vector<Bond> perceiveBonds(const std::vector<Atom>& atoms) {
  std::vector<Bond> bonds;
  if (atoms.size() < 2) return bonds;
  float maxCov = 0.0f;
  float minX = atoms[0].x, minY = atoms[0].y, minZ = atoms[0].z;
  for (const Atom& a : atoms) {
    maxCov = std::max(maxCov, element(a.element).covalentRadius);
    minX = std::min(minX, a.x);
    minY = std::min(minY, a.y);
    minZ = std::min(minZ, a.z);
  }
  const double cell = 2.0 * maxCov + kBondTolerance;
  // Cell coordinates, clamped to 21 bits each so that far-flung atoms share edge cells (still
  // correct: every pair in neighbouring cells is distance-checked).
  constexpr std::int64_t kMaxCell = (std::int64_t{1} << 21) - 2;
  const auto cellOf = [&](float v, float lo) {
    const double c = std::floor((static_cast<double>(v) - lo) / cell);
    return static_cast<std::int64_t>(std::clamp(c, 0.0, static_cast<double>(kMaxCell))) + 1;
  };
  const auto key = [](std::int64_t ix, std::int64_t iy, std::int64_t iz) {
    return static_cast<std::uint64_t>(ix) << 42 | static_cast<std::uint64_t>(iy) << 21 |
           static_cast<std::uint64_t>(iz);
  };
  const std::size_t n = atoms.size();
  std::vector<std::uint64_t> keys(n);
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) {
    keys[i] = key(cellOf(atoms[i].x, minX), cellOf(atoms[i].y, minY), cellOf(atoms[i].z, minZ));
    order[i] = static_cast<std::uint32_t>(i);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t l, std::uint32_t r) {
    return keys[l] != keys[r] ? keys[l] < keys[r] : l < r;
  });
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells;
  cells.reserve(n);
  for (std::size_t s = 0; s < n;) {
    std::size_t e = s;
    while (e < n && keys[order[e]] == keys[order[s]]) ++e;
    cells.emplace(keys[order[s]],
                  std::make_pair(static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(e)));
    s = e;
  }
  const double minD2 = static_cast<double>(kMinBondDistance) * kMinBondDistance;
  const auto mask = (std::uint64_t{1} << 21) - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Atom& ai = atoms[i];
    const double ri = element(ai.element).covalentRadius;
    const auto ix = static_cast<std::int64_t>(keys[i] >> 42);
    const auto iy = static_cast<std::int64_t>((keys[i] >> 21) & mask);
    const auto iz = static_cast<std::int64_t>(keys[i] & mask);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(ix + dx, iy + dy, iz + dz));
          if (it == cells.end()) continue;
          for (std::uint32_t s = it->second.first; s < it->second.second; ++s) {
            const std::uint32_t j = order[s];
            if (j <= i) continue;
            const Atom& aj = atoms[j];
            const double ddx = static_cast<double>(ai.x) - aj.x;
            const double ddy = static_cast<double>(ai.y) - aj.y;
            const double ddz = static_cast<double>(ai.z) - aj.z;
            const double d2 = ddx * ddx + ddy * ddy + ddz * ddz;
            const double cutoff = ri + element(aj.element).covalentRadius + kBondTolerance;
            if (d2 > minD2 && d2 < cutoff * cutoff) {
              bonds.push_back(Bond{static_cast<std::uint32_t>(i), j, 1});
            }
          }
        }
      }
    }
  }
  std::sort(bonds.begin(), bonds.end(),
            [](const Bond& l, const Bond& r) { return l.a != r.a ? l.a < r.a : l.b < r.b; });
  return bonds;
}

Bounds boundingSphere(const Molecule& molecule) {
  Bounds bounds{0.0f, 0.0f, 0.0f, 0.0f};
  if (molecule.atoms.empty()) return bounds;
  const Atom& first = molecule.atoms.front();
  double lo[3] = {first.x, first.y, first.z};
  double hi[3] = {first.x, first.y, first.z};
  float maxDisplay = 0.0f;
  for (const Atom& a : molecule.atoms) {
    const double p[3] = {a.x, a.y, a.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
    maxDisplay = std::max(maxDisplay, atomDisplayRadius(a.element));
  }
  const double c[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double maxD2 = 0.0;
  for (const Atom& a : molecule.atoms) {
    const double dx = a.x - c[0], dy = a.y - c[1], dz = a.z - c[2];
    maxD2 = std::max(maxD2, dx * dx + dy * dy + dz * dz);
  }
  bounds.cx = static_cast<float>(c[0]);
  bounds.cy = static_cast<float>(c[1]);
  bounds.cz = static_cast<float>(c[2]);
  bounds.radius = static_cast<float>(std::sqrt(maxD2)) + maxDisplay;
  return bounds;
}

}  // namespace jcf::molecule
