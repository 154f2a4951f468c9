#include "property_scene.h"

#include <stdexcept>

#include "jcf/molecule/molecule.hpp"
#include "jcf/scene/molecule_scene.h"

namespace jcf::property {

render::Scene ethanolScene() {
  static constexpr const char* kEthanol = R"(9
ethanol
C   -0.0014   -0.0021    0.0000
C    1.5127    0.0017    0.0000
O    1.9822    1.3370    0.0000
H   -0.3929    1.0176    0.0000
H   -0.3671   -0.5259    0.8870
H   -0.3671   -0.5259   -0.8870
H    1.8712   -0.5225    0.8870
H    1.8712   -0.5225   -0.8870
H    2.9422    1.3270    0.0000
)";
  molecule::ReadResult read =
      molecule::readMoleculeText(kEthanol, molecule::Format::Xyz, "ethanol.xyz");
  // The text is fixed: failing to read it is a bug in this file, not in what is tested.
  if (!read.molecule) throw std::logic_error("ethanol.xyz: " + read.error);
  return scene::sceneOf(*read.molecule);
}

}  // namespace jcf::property
