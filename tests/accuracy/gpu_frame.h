#pragma once
// One frame of the real pipeline for the accuracy tests: JCF text -> Config -> bundle (jcfc's
// pipeline, in-process) -> Renderer on Mesa llvmpipe -> RGBA8 pixels, plus the matching
// reference camera and ray tracer.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"
#include "jcf/render/scene.h"

namespace jcf::accuracy {

struct GpuFrame {
  Config config;
  bundle::Bundle bundle;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
  std::string error;               // non-empty: nothing rendered

  std::array<int, 3> pixel(int x, int y) const {
    const std::uint8_t* p = &rgba[static_cast<std::size_t>((y * width + x) * 4)];
    return {p[0], p[1], p[2]};
  }
};

// Needs a current GLES context.
GpuFrame renderJcf(const std::string& jcfText, const render::Scene& scene, int width, int height);

// A JCF with one shader `s` (its JSON body) on both objects, and `lights` (a JSON array).
std::string oneShaderJcf(const std::string& shader, const std::string& lights, bool orthographic);

// A few spheres of different sizes and colours, one behind another, and a two-coloured
// connector between two of them.
render::Scene smallScene(bool withConnector);

}  // namespace jcf::accuracy
