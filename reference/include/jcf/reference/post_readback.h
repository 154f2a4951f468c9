#pragma once
// What the GPU's post effects did, read back from a renderer after render(): the occlusion SSAO
// actually applied (after its blur and any half-resolution upsampling) and the view-space
// normals the surface pass wrote for it.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "jcf/render/renderer.h"

namespace jcf::reference {

struct AppliedOcclusion {
  int width = 0, height = 0;
  std::vector<double> occlusion;    // 1 - output / scene colour (brightest channel)
  std::vector<std::uint8_t> valid;  // scene colour bright enough for the ratio to be exact
};

// For a bundle whose post chain is one SSAO with intensity 1, reading `sceneColor` and writing
// "output": ssao_apply writes colour * (1 - ao), so ao = 1 - output / colour. Pixels whose
// brightest scene channel is below `minColor` (of 255: the background, dark rims) are invalid.
AppliedOcclusion appliedOcclusion(const render::Renderer& renderer,
                                  const std::string& sceneColor = "scene.color", int minColor = 64);

struct NormalImage {
  int width = 0, height = 0;
  std::vector<glm::dvec3> normal;     // decoded n * 0.5 + 0.5 (RGBA8), not renormalized
  std::vector<std::uint8_t> covered;  // alpha > 0: the surface pass drew the pixel
};

NormalImage readNormals(const render::Renderer& renderer,
                        const std::string& target = "scene.normal");

}  // namespace jcf::reference
