#include "jcf/scene/molecule_scene.h"

#include <algorithm>
#include <cmath>

#include "jcf/molecule/elements.hpp"

namespace jcf::scene {
namespace {

std::array<std::uint8_t, 4> srgb(std::uint8_t z) {
  const auto& e = molecule::element(z);
  auto byte = [](float c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255));
  };
  return {byte(e.color[0]), byte(e.color[1]), byte(e.color[2]), 255};
}

}  // namespace

render::Scene sceneOf(const molecule::Molecule& m) {
  render::Scene scene;
  scene.atoms.reserve(m.atoms.size());
  for (const auto& a : m.atoms)
    scene.atoms.push_back({a.x, a.y, a.z, molecule::atomDisplayRadius(a.element), srgb(a.element)});
  scene.connectors.reserve(m.bonds.size());
  for (const auto& b : m.bonds) {
    const auto& p = m.atoms[b.a];
    const auto& q = m.atoms[b.b];
    scene.connectors.push_back(
        {p.x, p.y, p.z, molecule::kBondRadius, q.x, q.y, q.z, srgb(p.element), srgb(q.element)});
  }
  molecule::Bounds bounds = molecule::boundingSphere(m);
  scene.centerX = bounds.cx;
  scene.centerY = bounds.cy;
  scene.centerZ = bounds.cz;
  scene.radius = bounds.radius;
  return scene;
}

}  // namespace jcf::scene
