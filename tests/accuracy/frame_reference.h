#pragma once
// The CPU reference of a GPU frame: its pixel camera, the ray tracer of its scene and each
// scene object's shading parameters from the frame's JCF (shared by the shading and shadow
// comparisons).

#include <memory>
#include <string>

#include "gpu_frame.h"
#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"
#include "jcf/reference/surface_shading.h"

namespace jcf::accuracy {

struct FrameReference {
  FrameReference(reference::PixelCamera c, reference::RayTracer t)
      : camera(std::move(c)), tracer(std::move(t)) {}
  FrameReference(const FrameReference&) = delete;  // `surfaces` points into the two above
  FrameReference& operator=(const FrameReference&) = delete;

  reference::PixelCamera camera;
  reference::RayTracer tracer;
  reference::SurfaceReference surfaces{};
};

// Null with `error` set when the JCF's shading has no reference.
std::unique_ptr<FrameReference> referenceOf(const GpuFrame& frame, const render::Scene& scene,
                                            std::string& error);

}  // namespace jcf::accuracy
