#pragma once
// The molecule apps' scene objects (jcf-render, the web page): atoms as ball-and-stick spheres
// (display radius per element), bonds as cylinders coloured by their two atoms, framed by the
// bounding sphere.

#include "jcf/molecule/molecule.hpp"
#include "jcf/render/scene.h"

namespace jcf::scene {

render::Scene sceneOf(const molecule::Molecule& molecule);

}  // namespace jcf::scene
