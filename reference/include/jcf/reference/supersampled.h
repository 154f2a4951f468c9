#pragma once
// The anti-aliasing reference: the same bundle rendered single-sampled at `factor` times the
// width and height, each factor x factor block averaged into one pixel (factor 4: 16 samples
// on a regular grid). Averaged in light (decoded, averaged, encoded again), what a pixel's
// area integrates: an MSAA resolve of sRGB storage (frames with post effects) averages the
// same way, one of an RGBA8 output (no post effect) averages display values and differs from
// it by the encoding on top of the coverage (docs/accuracy.md "Anti-aliasing"). The edge mask
// marks the pixels whose block is not uniform: silhouettes, intersections, outlines.

#include <cstdint>
#include <string>
#include <vector>

#include "jcf/reference/accumulation_buffer.h"
#include "jcf/render/renderer.h"

namespace jcf::reference {

struct SupersampledImage {
  ColorImage image;                 // width x height
  std::vector<std::uint8_t> edges;  // 1 where the block's channels differ by > the threshold
};

// `bundle` must be single-sampled (its camera "msaa" 1). Pixels count as edges when any channel
// varies by more than `edgeThreshold` (0..255) inside their block. On error returns an empty
// image and sets `error`.
SupersampledImage renderSupersampled(const bundle::Bundle& bundle, const render::Scene& scene,
                                     int width, int height, int factor, int edgeThreshold,
                                     std::string& error);

}  // namespace jcf::reference
