#pragma once
// How far an inverted-hull pass draws outside the objects' own surfaces: what the runtime must
// add to the atoms' bounds so framing and the near/far planes keep the whole hull
// (docs/bundle.md, camera.hullReach).

#include "jcf/bundle/bundle.h"

namespace jcf::plan {

// The farthest point of `object`'s hull from the object's own surface, as a multiple of the
// object's radius, for HULL_SIZE `hullSize` (shader_src/surface/atom.vert, connector.vert).
float hullReach(bundle::DrawObject object, double hullSize);

}  // namespace jcf::plan
