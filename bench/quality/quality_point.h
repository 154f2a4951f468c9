#pragma once
// One point of the run-time-against-error sweep (quality_bench).

#include <string>

#include "jcf/reference/image_error.h"

namespace jcf::quality {

struct QualityPoint {
  std::string effect;         // "ssao", "dof", "impostor", "shadow"
  std::string label;          // e.g. "16 samples, blur 4, full"
  std::string series;         // plot series, e.g. "blur 4, full"
  int samples = 0, blur = 0;  // SSAO
  double sigma = 0;           // DoF Gaussian sigma (output pixels)
  std::string layers;         // DoF borders
  std::string resolution;     // "full" / "half"
  std::string shadow;         // "hard" / "soft"
  int mapSize = 0, taps = 0;  // shadow map texels per side; soft filter taps
  std::string tag;            // plot label, when the effect's own is not enough
  // Run time on llvmpipe: median frame time with the effect over the median of the plain
  // Scientific style, frames interleaved in one run.
  double timeRatio = 0;
  double frameMs = 0, baselineMs = 0;  // the two medians (this machine, this run)
  // Static cost (compiler/budget, mid-range profile): the effect's passes in cycles per output
  // pixel, the whole frame, the effect's dearest program, and whether every limit passes.
  double effectCyclesPerPixel = 0, frameCyclesPerPixel = 0, programCycles = 0;
  double frameSamplesPerPixel = 0;  // texture samples per output pixel, the whole frame
  bool fitsBudget = false;
  std::string overLimits;  // the budget lines that fail, if any
  reference::ErrorStats error;
  // DoF with a near layer: the error on the band of a CoC radius (2 near sigma) either side of
  // the near layer's silhouettes (reference/near_band.h), where a hard near mask fails.
  bool hasBand = false;
  reference::ErrorStats bandError;
  reference::ErrorStats secondError;  // shadows: the accuracy tests' small scene
  double tolerance = 0;
  bool onFront = false;
  bool chosen = false;
};

}  // namespace jcf::quality
