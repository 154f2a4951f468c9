#pragma once
// The depth-of-field reference: Haeberli and Akeley's accumulation buffer. The sharp scene is
// rendered by the GPU once per aperture sample with the pinhole camera moved across the thin
// lens (Renderer::setLensJitter, render::jitterLens: the eye shifts, the projection is sheared
// so the focus plane stays put), and the frames are averaged in linear light (the outputs are
// display-encoded with exact sRGB, as surface.frag writes them; averaging light is what a lens
// does). The GPU draws the exact ray-cast impostors, so every frame is the exact scene for its
// pinhole; what remains is the aperture sampling (apertureSamples) and 8-bit frames.

#include <string>
#include <vector>

#include "jcf/reference/depth_of_field.h"
#include "jcf/render/renderer.h"

namespace jcf::reference {

struct ColorImage {
  int width = 0, height = 0;
  std::vector<double> rgb;  // display-encoded [0, 1], 3 per pixel, top row first
};

ColorImage colorImageOf(const render::TargetImage& image);

// `sharp` renders a bundle without DoF (a perspective camera). Its lens jitter is reset to the
// pinhole afterwards. On a render error returns an empty image and sets `error`.
ColorImage accumulateThinLens(render::Renderer& sharp, const render::Scene& scene,
                              const ThinLens& lens, int samples, std::string& error);

}  // namespace jcf::reference
