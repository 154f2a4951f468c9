#include "plan/hull_reach.h"

#include <cmath>

namespace jcf::plan {

float hullReach(bundle::DrawObject object, double hullSize) {
  switch (object) {
    case bundle::DrawObject::Atoms:
      // atom.vert: the sphere's radius times 1 + HULL_SIZE.
      return static_cast<float>(hullSize);
    case bundle::DrawObject::Connectors:
    case bundle::DrawObject::ConnectorQuads:
      // connector.vert: the radius and each end grow by HULL_SIZE * radius, so the rim of a
      // grown flat cap lies HULL_SIZE * radius out and past the original rim: sqrt(2) times.
      return static_cast<float>(std::sqrt(2.0) * hullSize);
    case bundle::DrawObject::FullscreenTriangle:
    case bundle::DrawObject::DrawnBounds:
      return 0.0f;
  }
  return 0.0f;
}

}  // namespace jcf::plan
