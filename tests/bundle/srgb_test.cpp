// The sRGB transfer function shared by jcfc, the runtime and the references (jcf/bundle/srgb.h):
// the standard's values, its knee, and the 8-bit round trip every colour makes (a JCF byte
// decoded by jcfc, encoded by the runtime's clear or by the reference, read back as a byte).
#include "jcf/bundle/srgb.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jcf::bundle {
namespace {

TEST(Srgb, StandardValues) {
  EXPECT_DOUBLE_EQ(srgbToLinear(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgbToLinear(1.0), 1.0);
  EXPECT_NEAR(srgbToLinear(0.5), 0.214041, 1e-6);       // mid-grey byte 128 is 21 % light
  EXPECT_NEAR(srgbToLinear(0.04045), 0.0031308, 1e-7);  // the knee, from both sides
  EXPECT_NEAR(linearToSrgb(0.18), 0.461356, 1e-6);      // 18 % grey card
  EXPECT_DOUBLE_EQ(linearToSrgb(-1.0), 0.0);            // clamped as an RGBA8 target clamps
  EXPECT_DOUBLE_EQ(linearToSrgb(2.0), 1.0);
  // Not gamma 2: byte 64 of a half-lit surface differs by levels, not rounding.
  double light = 0.5 * srgbToLinear(64 / 255.0);
  EXPECT_GT(std::fabs(255 * linearToSrgb(light) - 255 * std::sqrt(0.5 * 64 * 64 / 65025.0)), 0.5);
}

TEST(Srgb, ContinuousAndIncreasingAcrossTheKnee) {
  for (double k : {0.04045, 0.0031308}) {
    double below = k == 0.04045 ? srgbToLinear(k - 1e-9) : linearToSrgb(k - 1e-9);
    double above = k == 0.04045 ? srgbToLinear(k + 1e-9) : linearToSrgb(k + 1e-9);
    EXPECT_NEAR(below, above, 1e-7) << k;
  }
  double previous = -1;
  for (int i = 0; i <= 4096; ++i) {
    double v = linearToSrgb(i / 4096.0);
    EXPECT_GT(v, previous) << i;
    previous = v;
  }
}

TEST(Srgb, EveryByteRoundTripsInFloatAndDouble) {
  for (int b = 0; b <= 255; ++b) {
    float f = static_cast<float>(srgbToLinear(b / 255.0));  // what jcfc bakes
    EXPECT_EQ(std::lround(255 * linearToSrgb(f)), b) << "float " << b;
    EXPECT_EQ(std::lround(255 * linearToSrgb(srgbToLinear(b / 255.0))), b) << "double " << b;
  }
}

}  // namespace
}  // namespace jcf::bundle
