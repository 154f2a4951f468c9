#pragma once
// Error figures of an image against its reference: RMSE, largest error and the share of pixels
// whose error exceeds a tolerance, over the pixels a mask selects.

#include <cstdint>
#include <vector>

namespace jcf::reference {

struct ErrorStats {
  double rmse = 0;       // sqrt(mean(e^2)) over the selected pixels
  double maxError = 0;   // largest |e|
  double shareOver = 0;  // share of the selected pixels with |e| > tolerance
  std::size_t pixels = 0;
};

// Per-pixel scalar errors a[i] - b[i]; an empty mask selects every pixel.
ErrorStats compareScalar(const std::vector<double>& a, const std::vector<double>& b,
                         const std::vector<std::uint8_t>& mask, double tolerance);
// RGB triples (3 per pixel); the pixel's error is the RMS over its three channels.
ErrorStats compareRgb(const std::vector<double>& a, const std::vector<double>& b,
                      const std::vector<std::uint8_t>& mask, double tolerance);

}  // namespace jcf::reference
