#pragma once
// A GPU frame held against the shading reference, pixel by pixel.

#include <string>

#include "gpu_frame.h"
#include "jcf/reference/surface_shading.h"

namespace jcf::accuracy {

struct ShadingComparison {
  int pixels = 0;
  int excluded = 0;          // within half a pixel of a band border, half or silhouette
  int maxError = 0;          // over the other pixels, in 1/255 steps, any channel
  int offByOne = 0;          // of the other pixels: largest channel error exactly 1
  int maxErrorExcluded = 0;  // for the record: the excluded pixels' largest error
  int covered = 0;           // pixels whose centre shows the molecule
  std::string worst;         // where maxError occurred, for failure messages
  double excludedShare() const { return pixels ? double(excluded) / pixels : 0; }
};

// The reference's parameters come from frame.config; `error` is set when they cannot.
ShadingComparison compareShading(const GpuFrame& frame, const render::Scene& scene,
                                 std::string& error);

}  // namespace jcf::accuracy
