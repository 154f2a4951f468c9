#pragma once
// The molecule every generated JCF is rendered with: ethanol read from XYZ text by the real
// molecule reader (bonds perceived), so both scene objects have instances.

#include "jcf/render/scene.h"

namespace jcf::property {

render::Scene ethanolScene();

}  // namespace jcf::property
