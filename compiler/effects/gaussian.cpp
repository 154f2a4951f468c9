#include "jcf/effects/gaussian.hpp"

#include <cmath>

#include "jcf/effects/glsl_format.hpp"

namespace jcf::effects {

std::vector<float> gaussianWeights(float sigmaPixels) {
  if (!(sigmaPixels > 0.0f)) return {1.0f};
  const double sigma = sigmaPixels;
  const auto radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> w(static_cast<size_t>(radius) + 1);
  double sum = 0.0;
  for (int i = 0; i <= radius; ++i) {
    w[static_cast<size_t>(i)] = std::exp(-0.5 * (i * i) / (sigma * sigma));
    sum += (i == 0 ? 1.0 : 2.0) * w[static_cast<size_t>(i)];
  }
  std::vector<float> out;
  out.reserve(w.size());
  for (double x : w) out.push_back(static_cast<float>(x / sum));
  return out;
}

std::vector<BlurTap> gaussianTaps(float sigmaPixels, bool bilinear) {
  const std::vector<float> w = gaussianWeights(sigmaPixels);
  std::vector<BlurTap> taps;
  taps.push_back({0.0f, w[0]});
  if (!bilinear) {
    for (size_t i = 1; i < w.size(); ++i) taps.push_back({static_cast<float>(i), w[i]});
    return taps;
  }
  for (size_t i = 1; i < w.size(); i += 2) {
    const double w0 = w[i];
    const double w1 = i + 1 < w.size() ? w[i + 1] : 0.0;
    const double sum = w0 + w1;
    // A tiny sigma's outer weights are below float's range: no tap (0 / 0 would be NaN, which
    // jcfc would write into the shader as the literal `nan`).
    if (!(sum > 0.0)) break;
    const double offset = (static_cast<double>(i) * w0 + static_cast<double>(i + 1) * w1) / sum;
    taps.push_back({static_cast<float>(offset), static_cast<float>(sum)});
  }
  return taps;
}

std::string glslTapList(const std::vector<BlurTap>& taps) {
  std::string s;
  for (size_t i = 0; i < taps.size(); ++i) {
    if (i != 0) s += ',';
    s += "vec2(" + glslFloat(taps[i].offset) + "," + glslFloat(taps[i].weight) + ")";
  }
  return s;
}

}  // namespace jcf::effects
