#include "jcf/reference/supersampled.h"

#include <algorithm>
#include <array>
#include <memory>

#include "jcf/bundle/srgb.h"

namespace jcf::reference {
namespace {

// The block's mean in [0, 1] per channel (display-encoded: the mean of its light, as a pixel's
// area integrates it), and whether any channel spans more than threshold.
struct Block {
  std::array<double, 3> mean{};
  bool edge = false;
};

Block averageBlock(const render::TargetImage& big, int x, int y, int factor, int threshold) {
  Block out;
  std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
  for (int dy = 0; dy < factor; ++dy)
    for (int dx = 0; dx < factor; ++dx) {
      const std::size_t at =
          (static_cast<std::size_t>(y * factor + dy) * static_cast<std::size_t>(big.width) +
           static_cast<std::size_t>(x * factor + dx)) *
          4;
      for (int c = 0; c < 3; ++c) {
        const int v = big.rgba[at + static_cast<std::size_t>(c)];
        out.mean[static_cast<std::size_t>(c)] += bundle::srgbToLinear(v / 255.0);
        lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], v);
        hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], v);
      }
    }
  for (std::size_t c = 0; c < 3; ++c) {
    out.mean[c] = bundle::linearToSrgb(out.mean[c] / (factor * factor));
    out.edge = out.edge || hi[c] - lo[c] > threshold;
  }
  return out;
}

}  // namespace

SupersampledImage renderSupersampled(const bundle::Bundle& bundle, const render::Scene& scene,
                                     int width, int height, int factor, int edgeThreshold,
                                     std::string& error) {
  SupersampledImage out;
  std::unique_ptr<render::Renderer> renderer =
      render::Renderer::create(bundle, width * factor, height * factor, error);
  if (!renderer) return out;
  if (error = renderer->render(scene); !error.empty()) return out;
  const render::TargetImage big = renderer->readOutputImage();
  out.image.width = width;
  out.image.height = height;
  out.image.rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  out.edges.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Block b = averageBlock(big, x, y, factor, edgeThreshold);
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x);
      std::copy(b.mean.begin(), b.mean.end(), out.image.rgb.begin() + static_cast<long>(i * 3));
      out.edges[i] = b.edge ? 1 : 0;
    }
  return out;
}

}  // namespace jcf::reference
