// The bounding sphere the renderer frames.
#include <algorithm>
#include <cmath>

#include "jcf/molecule/elements.hpp"
#include "jcf/molecule/molecule.hpp"

namespace jcf::molecule {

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
