#pragma once
// The molecule app's scene objects: atoms as ball-and-stick spheres (display radius per
// element), bonds as cylinders coloured by their two atoms, framed by the bounding sphere.

#include "jcf/molecule/molecule.hpp"
#include "jcf/render/scene.h"

namespace jcf::molrender {

render::Scene sceneOf(const molecule::Molecule& molecule);

}  // namespace jcf::molrender
