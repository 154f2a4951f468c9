#include "shading_comparison.h"

#include <algorithm>
#include <cstdlib>

#include "frame_reference.h"

namespace jcf::accuracy {

ShadingComparison compareShading(const GpuFrame& frame, const render::Scene& scene,
                                 std::string& error) {
  ShadingComparison c;
  auto frameRef = referenceOf(frame, scene, error);
  if (!frameRef) return c;
  const reference::SurfaceReference& ref = frameRef->surfaces;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      ++c.pixels;
      double cx = x + 0.5, cy = y + 0.5;
      reference::ShadedSample s = ref.sample(cx, cy);
      if (s.hit) ++c.covered;
      std::array<int, 3> gpu = frame.pixel(x, y);
      int err = 0;
      for (std::size_t i = 0; i < 3; ++i) err = std::max(err, std::abs(gpu[i] - s.display[i]));
      if (!ref.uniformAround(cx, cy, 0.5)) {
        ++c.excluded;
        c.maxErrorExcluded = std::max(c.maxErrorExcluded, err);
        continue;
      }
      if (err == 1) ++c.offByOne;
      if (err > c.maxError) {
        c.maxError = err;
        c.worst = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): gpu " +
                  std::to_string(gpu[0]) + " " + std::to_string(gpu[1]) + " " +
                  std::to_string(gpu[2]) + ", reference " + std::to_string(s.display[0]) + " " +
                  std::to_string(s.display[1]) + " " + std::to_string(s.display[2]) +
                  (s.hit ? "" : " (background)");
      }
    }
  return c;
}

}  // namespace jcf::accuracy
