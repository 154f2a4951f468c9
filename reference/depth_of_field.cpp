#include "jcf/reference/depth_of_field.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace jcf::reference {

double ThinLens::cocPixels(double z) const {
  return cocScale * std::abs(1.0 / z - 1.0 / focusDistance);
}

double DofLayers::impliedCocPixels(double t) const {
  const auto& tr = borders;
  double sn = tr[1] > 0 ? nearBlur : 0.0;
  double sf = tr[2] < 1 ? farBlur : 0.0;
  if (t < tr[1]) return t <= tr[0] ? 2 * sn : 2 * sn * (tr[1] - t) / (tr[1] - tr[0]);
  if (t > tr[2]) return t >= tr[3] ? 2 * sf : 2 * sf * (t - tr[2]) / (tr[3] - tr[2]);
  return 0;
}

ThinLens thinLensFor(const DofLayers& layers, double nearPlane, double farPlane, double tanHalfFovY,
                     int heightPixels) {
  auto depth = [&](double t) { return nearPlane + t * (farPlane - nearPlane); };
  constexpr int kPoints = 512, kCandidates = 1000;
  std::vector<double> inverse(kPoints), implied(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    double t = (i + 0.5) / kPoints;
    inverse[static_cast<std::size_t>(i)] = 1.0 / depth(t);
    implied[static_cast<std::size_t>(i)] = layers.impliedCocPixels(t);
  }
  ThinLens best;
  best.focusDistance = depth(0.5 * (layers.borders[1] + layers.borders[2]));
  double bestResidual = 0;
  for (double c : implied) bestResidual += c * c;  // the pinhole (K = 0)
  for (int k = 0; k <= kCandidates; ++k) {
    double zf = depth(static_cast<double>(k) / kCandidates);
    double gc = 0, gg = 0, cc = 0;
    for (std::size_t i = 0; i < inverse.size(); ++i) {
      double g = std::abs(inverse[i] - 1.0 / zf);
      gc += g * implied[i];
      gg += g * g;
      cc += implied[i] * implied[i];
    }
    if (gg <= 0 || gc <= 0) continue;
    double scale = gc / gg;
    double residual = cc - scale * gc;  // sum (K g - c)^2 at the optimal K
    if (residual < bestResidual) {
      bestResidual = residual;
      best.focusDistance = zf;
      best.cocScale = scale;
    }
  }
  best.aperture = best.cocScale * 2.0 * tanHalfFovY / heightPixels;
  return best;
}

std::vector<glm::dvec2> apertureSamples(int count) {
  std::vector<glm::dvec2> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    double r = std::sqrt((i + 0.5) / count);
    double a = i * golden;
    out.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return out;
}

}  // namespace jcf::reference
