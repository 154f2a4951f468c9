#include "shadow_error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "jcf/reference/pixel_camera.h"
#include "jcf/reference/ray_tracer.h"
#include "jcf/reference/shading_from_config.h"

namespace jcf::quality {

DisplayImage shadowReference(const Config& config, const bundle::Bundle& bundle,
                             const render::Scene& scene, int width, int height, bool shadows) {
  auto camera = reference::PixelCamera::frame(bundle.camera, scene, width, height);
  auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
  auto atom = reference::shadingFromConfig(config, "atom");
  auto connector = reference::shadingFromConfig(config, "connector");
  if (!atom.error.empty() || !connector.error.empty())
    throw std::runtime_error("no shading reference: " + atom.error + connector.error);
  if (!shadows)
    for (auto* p : {&atom.params, &connector.params})
      for (auto& light : p->lights) light.shadow.mode = reference::ShadowMode::None;
  const auto& bg = bundle.camera.background;
  reference::SurfaceReference surfaces{&tracer, &camera, atom.params, connector.params,
                                       glm::dvec3(bg[0], bg[1], bg[2])};
  DisplayImage out{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 3)};
  // Rows split over two threads: a soft shadow is 256 rays per pixel (the machine has 2 cores).
  auto rows = [&](int first, int step) {
    for (int y = first; y < height; y += step)
      for (int x = 0; x < width; ++x) {
        auto d = surfaces.sample(x + 0.5, y + 0.5).display;
        std::copy(d.begin(), d.end(), out.rgb.begin() + (std::size_t(y) * width + x) * 3);
      }
  };
  std::thread other(rows, 1, 2);
  rows(0, 2);
  other.join();
  return out;
}

DisplayImage fromRgba(const std::vector<std::uint8_t>& rgba, int width, int height) {
  DisplayImage out{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 3)};
  if (rgba.size() != out.rgb.size() / 3 * 4) throw std::runtime_error("read-back size mismatch");
  for (std::size_t i = 0; i < out.rgb.size(); ++i) out.rgb[i] = rgba[i / 3 * 4 + i % 3];
  return out;
}

reference::ErrorStats displayError(const DisplayImage& image, const DisplayImage& truth,
                                   double tolerance) {
  reference::ErrorStats s;
  s.pixels = std::size_t(truth.width) * truth.height;
  if (image.rgb.size() != truth.rgb.size()) throw std::runtime_error("image size mismatch");
  double squares = 0;
  std::size_t over = 0;
  for (std::size_t i = 0; i < s.pixels; ++i) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      int e = std::abs(int(image.rgb[i * 3 + c]) - int(truth.rgb[i * 3 + c]));
      squares += double(e) * e;
      worst = std::max(worst, e);
    }
    s.maxError = std::max(s.maxError, double(worst));
    if (worst > tolerance) ++over;
  }
  s.rmse = std::sqrt(squares / (3.0 * double(s.pixels)));
  s.shareOver = double(over) / double(s.pixels);
  return s;
}

}  // namespace jcf::quality
