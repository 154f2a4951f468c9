#include "jcf/reference/image_error.h"

#include <algorithm>
#include <cmath>

namespace jcf::reference {
namespace {

ErrorStats summarize(const std::vector<double>& errors, const std::vector<std::uint8_t>& mask,
                     double tolerance) {
  ErrorStats s;
  double sum = 0;
  std::size_t over = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!mask.empty() && !mask[i]) continue;
    double e = std::abs(errors[i]);
    sum += e * e;
    s.maxError = std::max(s.maxError, e);
    if (e > tolerance) ++over;
    ++s.pixels;
  }
  if (s.pixels) {
    s.rmse = std::sqrt(sum / static_cast<double>(s.pixels));
    s.shareOver = static_cast<double>(over) / static_cast<double>(s.pixels);
  }
  return s;
}

}  // namespace

ErrorStats compareScalar(const std::vector<double>& a, const std::vector<double>& b,
                         const std::vector<std::uint8_t>& mask, double tolerance) {
  std::vector<double> e(std::min(a.size(), b.size()));
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = a[i] - b[i];
  return summarize(e, mask, tolerance);
}

ErrorStats compareRgb(const std::vector<double>& a, const std::vector<double>& b,
                      const std::vector<std::uint8_t>& mask, double tolerance) {
  std::vector<double> e(std::min(a.size(), b.size()) / 3);
  for (std::size_t i = 0; i < e.size(); ++i) {
    double s = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      double d = a[i * 3 + c] - b[i * 3 + c];
      s += d * d;
    }
    e[i] = std::sqrt(s / 3);
  }
  return summarize(e, mask, tolerance);
}

}  // namespace jcf::reference
