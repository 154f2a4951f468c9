#include "frame_reference.h"

#include "jcf/reference/shading_from_config.h"

namespace jcf::accuracy {

std::unique_ptr<FrameReference> referenceOf(const GpuFrame& frame, const render::Scene& scene,
                                            std::string& error) {
  auto camera =
      reference::PixelCamera::frame(frame.bundle.camera, scene, frame.width, frame.height);
  auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
  auto atom = reference::shadingFromConfig(frame.config, "atom");
  auto connector = reference::shadingFromConfig(frame.config, "connector");
  error = !atom.error.empty() ? atom.error : connector.error;
  if (!error.empty()) return nullptr;
  auto out = std::make_unique<FrameReference>(std::move(camera), std::move(tracer));
  const auto& bg = frame.bundle.camera.background;
  out->surfaces = {&out->tracer, &out->camera, atom.params, connector.params,
                   glm::dvec3(bg[0], bg[1], bg[2])};
  return out;
}

}  // namespace jcf::accuracy
