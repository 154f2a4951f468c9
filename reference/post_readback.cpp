#include "jcf/reference/post_readback.h"

#include <algorithm>

#include "jcf/bundle/srgb.h"
#include "jcf/render/readback.h"

namespace jcf::reference {

AppliedOcclusion appliedOcclusion(const render::Renderer& renderer, const std::string& sceneColor,
                                  int minColor) {
  render::TargetImage colour = render::readTargetNamed(renderer, sceneColor);
  render::TargetImage output = renderer.readOutputImage();
  AppliedOcclusion out;
  if (colour.rgba.size() != output.rgba.size() || colour.rgba.empty()) return out;
  out.width = output.width;
  out.height = output.height;
  std::size_t pixels = output.rgba.size() / 4;
  out.occlusion.assign(pixels, 0.0);
  out.valid.assign(pixels, 0);
  for (std::size_t i = 0; i < pixels; ++i) {
    std::size_t brightest = i * 4;
    for (std::size_t c = 1; c < 3; ++c)
      if (colour.rgba[i * 4 + c] > colour.rgba[brightest]) brightest = i * 4 + c;
    if (colour.rgba[brightest] < minColor) continue;
    out.valid[i] = 1;
    // The apply multiplies light (the scene colour is sRGB storage): compare decoded values.
    out.occlusion[i] = std::clamp(1.0 - bundle::srgbToLinear(output.rgba[brightest] / 255.0) /
                                            bundle::srgbToLinear(colour.rgba[brightest] / 255.0),
                                  0.0, 1.0);
  }
  return out;
}

NormalImage readNormals(const render::Renderer& renderer, const std::string& target) {
  render::TargetImage image = render::readTargetNamed(renderer, target);
  NormalImage out{image.width, image.height, {}, {}};
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    out.normal.push_back({image.rgba[i] / 127.5 - 1.0, image.rgba[i + 1] / 127.5 - 1.0,
                          image.rgba[i + 2] / 127.5 - 1.0});
    out.covered.push_back(image.rgba[i + 3] > 0 ? 1 : 0);
  }
  return out;
}

}  // namespace jcf::reference
