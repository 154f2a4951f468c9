#include "frame_timing.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace jcf::quality {
namespace {

double frameMs(render::Renderer& r, const render::Scene& scene) {
  std::string error = r.render(scene, true);
  if (!error.empty()) throw std::runtime_error(error);
  double ms = 0;
  for (const auto& t : r.timings()) ms += t.milliseconds;
  return ms;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TimingRatio interleavedRatio(render::Renderer& subject, render::Renderer& baseline,
                             const render::Scene& scene, int frames) {
  frameMs(subject, scene);  // warm-up: first-use shader compilation in the driver
  frameMs(baseline, scene);
  std::vector<double> a, b;
  for (int i = 0; i < frames; ++i) {
    a.push_back(frameMs(subject, scene));
    b.push_back(frameMs(baseline, scene));
  }
  // Each frame against the baseline frame right after it: load on the shared machine changes
  // slowly compared with a frame, so adjacent pairs see the same load; the median of the pair
  // ratios discards the pairs a burst hit.
  std::vector<double> ratios;
  for (std::size_t i = 0; i < a.size(); ++i) ratios.push_back(a[i] / b[i]);
  TimingRatio r;
  r.medianMs = median(a);
  r.baselineMedianMs = median(b);
  r.ratio = median(ratios);
  return r;
}

}  // namespace jcf::quality
