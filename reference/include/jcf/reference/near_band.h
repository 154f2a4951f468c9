#pragma once
// Where the near layer's silhouettes are: the pixels whose pinhole hit lies in the near layer
// or near transition (normalized depth t < TR1), and the band within a circle-of-confusion
// radius of the border between those and the rest. A lens spreads a blurred foreground over
// that band on both sides of its edge; a compose that keeps the near layer's own mask hard
// fails there, so the DoF tests and the bench measure it apart from the whole image.

#include <cstdint>
#include <vector>

#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"

namespace jcf::reference {

// 1 where the primary ray's nearest hit has t = (view distance - near) / (far - near) < tr1
// (the GPU's linear depth); the background (no hit, t = 1) is never near. Top row first.
std::vector<std::uint8_t> nearLayerPixels(const PixelCamera& camera, const RayTracer& tracer,
                                          double tr1);

// 1 where a disc of `radius` pixels around the pixel centre holds both a pixel of `inside` and
// one outside it: the band of half-width `radius` along the border of `inside`.
std::vector<std::uint8_t> borderBand(const std::vector<std::uint8_t>& inside, int width, int height,
                                     int radius);

}  // namespace jcf::reference
