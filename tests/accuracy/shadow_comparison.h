#pragma once
// A shadowed GPU frame held against the ray-traced reference (shadow rays, shadow_rays.h):
// root-mean-square error over the whole image, and the same against the unshadowed reference
// (how much the shadows themselves change the picture), in 1/255 steps of the display bytes.

#include <string>

#include "gpu_frame.h"
#include "jcf/render/scene.h"

namespace jcf::accuracy {

struct ShadowComparison {
  double rmse = 0;            // GPU vs the shadow-ray reference, any channel, all pixels
  double rmseUnshadowed = 0;  // GPU vs the reference with shadows off
  int maxError = 0;
};

ShadowComparison compareShadows(const GpuFrame& frame, const render::Scene& scene,
                                std::string& error);

// The largest channel difference between two frames of the same scene, over the pixels whose
// centre shows a surface facing light `slot` of `frame.config` with n.l > `minNDotL`
// (the lit side, where a shadow map must not darken a lone sphere), and how many there are.
struct LitDifference {
  int maxError = 0;
  int pixels = 0;
  int differing = 0;
};
LitDifference litDifference(const GpuFrame& a, const GpuFrame& b, const render::Scene& scene,
                            std::size_t slot, double minNDotL);

}  // namespace jcf::accuracy
