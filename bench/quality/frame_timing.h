#pragma once
// GPU time of a frame on llvmpipe as a ratio to a baseline renderer, measured side by side:
// frames alternate between the two (so drift and other load on the shared machine hit both),
// each frame's time is the sum of its glFinish-bracketed passes (Renderer::render(scene, true)),
// and the ratio is the median over the frames of (frame / the baseline frame right after it).

#include "jcf/render/renderer.h"

namespace jcf::quality {

struct TimingRatio {
  double ratio = 0, medianMs = 0, baselineMedianMs = 0;
};

TimingRatio interleavedRatio(render::Renderer& subject, render::Renderer& baseline,
                             const render::Scene& scene, int frames);

}  // namespace jcf::quality
