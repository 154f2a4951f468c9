#pragma once
// The shadow-ray reference of a frame (reference/shadow_rays.h through the shading reference,
// as tests/accuracy/shadow_test.cpp holds the GPU against it) and a GPU frame's error against
// it, in 1/255 steps of the display bytes over every channel of every pixel.

#include <cstdint>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/reference/image_error.h"
#include "jcf/render/scene.h"

namespace jcf::quality {

struct DisplayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 per pixel, top row first
};

// The exact image of `config` (compiled into `bundle`) on `scene`: surfaces shaded in double,
// shadows by shadow rays (the soft light as the area light the filter stands for), or none
// when `shadows` is false. Throws std::runtime_error when the shading has no reference.
DisplayImage shadowReference(const Config& config, const bundle::Bundle& bundle,
                             const render::Scene& scene, int width, int height, bool shadows);

// An RGBA8 read-back (top row first) without its alpha.
DisplayImage fromRgba(const std::vector<std::uint8_t>& rgba, int width, int height);

// RMSE and largest channel error in 1/255 steps; shareOver: pixels with a channel off by more
// than `tolerance` steps. Both images the same size.
reference::ErrorStats displayError(const DisplayImage& image, const DisplayImage& truth,
                                   double tolerance);

}  // namespace jcf::quality
