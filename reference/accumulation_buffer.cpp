#include "jcf/reference/accumulation_buffer.h"

#include <cmath>

#include "jcf/bundle/srgb.h"

namespace jcf::reference {

ColorImage colorImageOf(const render::TargetImage& image) {
  ColorImage out{image.width, image.height, {}};
  out.rgb.reserve(image.rgba.size() / 4 * 3);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c) out.rgb.push_back(image.rgba[i + c] / 255.0);
  return out;
}

ColorImage accumulateThinLens(render::Renderer& sharp, const render::Scene& scene,
                              const ThinLens& lens, int samples, std::string& error) {
  std::vector<glm::dvec2> lensPoints =
      lens.aperture > 0 ? apertureSamples(samples) : std::vector<glm::dvec2>{{0, 0}};
  std::vector<double> linear;
  ColorImage out;
  for (const auto& s : lensPoints) {
    sharp.setLensJitter(static_cast<float>(s.x * lens.aperture),
                        static_cast<float>(s.y * lens.aperture),
                        static_cast<float>(lens.focusDistance));
    error = sharp.render(scene);
    if (!error.empty()) break;
    ColorImage frame = colorImageOf(sharp.readOutputImage());
    if (linear.empty()) {
      linear.assign(frame.rgb.size(), 0.0);
      out.width = frame.width;
      out.height = frame.height;
    }
    for (std::size_t i = 0; i < frame.rgb.size(); ++i)
      linear[i] += bundle::srgbToLinear(frame.rgb[i]);
  }
  sharp.setLensJitter(0, 0, 0);
  if (!error.empty()) return {};
  out.rgb.resize(linear.size());
  for (std::size_t i = 0; i < linear.size(); ++i)
    out.rgb[i] = bundle::linearToSrgb(linear[i] / static_cast<double>(lensPoints.size()));
  return out;
}

}  // namespace jcf::reference
