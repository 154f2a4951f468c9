// What the shaders' mediump arithmetic costs in colour: the same formulas in fp16 (software
// binary16, half_float.h) and in fp32, swept densely; the difference must stay under one 8-bit
// step of the display value. Toon bands are compared allowing a border to move by 1/255 in
// n.l (a band border is a discontinuity: any rounding moves it a little, fp32 too).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <limits>

#include "half_float.h"
#include "jcf/bundle/srgb.h"
#include "shading_models.h"

namespace jcf::stability {
namespace {

constexpr float kStep = 1.0f / 255.0f;

// The vertex stage decodes in highp: float here.
float srgbToLinear(int c) { return bundle::srgbToLinear(static_cast<float>(c) / 255.0f); }

// Display values clamp to [0, 1] in the RGBA8 target; a non-finite fp16 value is an error.
float displayError(float fp16, float fp32) {
  if (!std::isfinite(fp16)) return std::numeric_limits<float>::infinity();
  return std::fabs(std::fmin(fp16, 1.0f) - std::fmin(fp32, 1.0f));
}

TEST(HalfFloat, RoundsLikeIeeeBinary16) {
  EXPECT_EQ(roundToHalf(1.0f + 1.0f / 4096, Subnormals::Keep), 1.0f);  // tie to even
  EXPECT_EQ(roundToHalf(1.0f + 3.0f / 2048, Subnormals::Keep), 1.0f + 1.0f / 512);
  EXPECT_EQ(roundToHalf(65504.0f, Subnormals::Keep), 65504.0f);
  EXPECT_TRUE(std::isinf(roundToHalf(65520.0f, Subnormals::Keep)));
  EXPECT_EQ(roundToHalf(65519.0f, Subnormals::Keep), 65504.0f);
  EXPECT_EQ(roundToHalf(std::ldexp(1.0f, -24), Subnormals::Keep), std::ldexp(1.0f, -24));
  EXPECT_EQ(roundToHalf(std::ldexp(1.0f, -26), Subnormals::Keep), 0.0f);
  EXPECT_EQ(roundToHalf(std::ldexp(1.0f, -15), Subnormals::Flush), 0.0f);
  EXPECT_EQ(roundToHalf(-std::ldexp(1.0f, -14), Subnormals::Flush), -std::ldexp(1.0f, -14));
#ifdef __FLT16_MAX__
  // Where the compiler has _Float16, the software rounding must agree with it everywhere.
  std::uint32_t mismatches = 0;
  for (std::uint32_t bits = 0x2f800000u; bits < 0x47900000u; bits += 4099) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    float hw = static_cast<float>(static_cast<_Float16>(f));
    mismatches += hw != roundToHalf(f, Subnormals::Keep);
  }
  EXPECT_EQ(mismatches, 0u);
#endif
}

// surface.frag's polynomial sRGB encode against the exact transfer function, in float.
TEST(SrgbEncode, PolynomialWithinAHundredthOfALevel) {
  float worst = 0;
  for (int i = 0; i <= 1 << 20; ++i) {
    float x = static_cast<float>(i) / (1 << 20);
    worst = std::fmax(worst, std::fabs(linearToSrgb(x) - bundle::linearToSrgb(x)));
  }
  std::printf("polynomial sRGB encode: max error %.6f (%.4f steps)\n", worst, worst * 255);
  EXPECT_LT(worst * 255, 0.015f);
}

struct ToonCase {
  double scale, bias, exponent;
  int steps;
};

// Worst display error of a toon sphere over n.l in [-1, 1] and every 15th sRGB albedo.
float toonWorst(const ToonCase& c) {
  ToonConstants t = toonConstants(c.scale, c.bias, c.exponent, c.steps);
  float worst = 0;
  for (int a = 0; a <= 255; a += 15) {
    float albedo = srgbToLinear(a);
    for (int i = 0; i <= 2000; ++i) {
      float nDotL = -1.0f + static_cast<float>(i) / 1000.0f;
      float h = toonPixel<Half>(t, nDotL, albedo, 1.0f);
      float e = displayError(h, toonPixel<float>(t, nDotL, albedo, 1.0f));
      for (float shift : {-kStep, kStep})
        e = std::fmin(e, displayError(h, toonPixel<float>(t, nDotL + shift, albedo, 1.0f)));
      worst = std::fmax(worst, e);
    }
  }
  return worst;
}

TEST(MediumpEmulation, ToonBandsStayWithinOneStep) {
  const ToonCase cases[] = {
      {0.5, 0.5, 1, 4},    {0.5, 0.5, 2, 2},    {0.5, 0.5, 2, 4},  {0.5, 0.5, 2, 8},
      {0.5, 0.65, 1, 4},   {0.5, 0.5, 0.3, 4},  {0.5, 0.5, 8, 16}, {0.5, 0.5, 64, 64},
      {1, 0.01, 3, 256},   {0.02, 0.01, 16, 4}, {100, 100, 2, 1},  {-0.5, 1, 2, 4},
      {0.5, -0.49, 1, 64}, {0.5, 0.5, 1e-3, 4},
  };
  for (const auto& c : cases) {
    float worst = toonWorst(c);
    std::printf("toon scale %g bias %g exponent %g steps %d: max fp16 error %.5f (%.2f steps)\n",
                c.scale, c.bias, c.exponent, c.steps, worst, worst * 255);
    EXPECT_LT(worst, kStep) << c.scale << " " << c.bias << " " << c.exponent << " " << c.steps;
  }
}

// Worst display error of the basic BRDF over view and light angles, albedo and metallic.
float basicWorst(float smoothness) {
  float worst = 0;
  for (float metallic : {0.0f, 0.3f, 1.0f})
    for (int a : {0, 5, 40, 200, 255})
      for (int vi = 0; vi < 90; vi += 4)
        for (int li = -89; li <= 89; li += 2)
          for (float azimuth : {0.0f, 0.5f})
            for (float lightColor : {1.0f, 0.05f}) {
              float va = static_cast<float>(vi) * 0.01745329f;
              float la = static_cast<float>(li) * 0.01745329f;
              Vec3 n{0, 0, 1}, v{std::sin(va), 0, std::cos(va)};
              Vec3 l{std::sin(la) * std::cos(azimuth), std::sin(la) * std::sin(azimuth),
                     std::cos(la)};
              float albedo = srgbToLinear(a);
              float h = basicPixel<Half>(smoothness, metallic, albedo, n, v, l, lightColor);
              float f = basicPixel<float>(smoothness, metallic, albedo, n, v, l, lightColor);
              worst = std::fmax(worst, displayError(h, f));
            }
  return worst;
}

TEST(MediumpEmulation, BasicShadingStaysWithinOneStep) {
  for (float smoothness : {0.0f, 0.15f, 0.5f, 0.8f, 0.9f, 0.95f, 1.0f}) {
    float worst = basicWorst(smoothness);
    std::printf("basic smoothness %.2f: max fp16 error %.5f (%.2f steps)\n", smoothness, worst,
                worst * 255);
    EXPECT_LT(worst, kStep) << "smoothness " << smoothness;
  }
}

TEST(MediumpEmulation, FlushedSubnormalsStayWithinOneStep) {
  // ESSL lets mediump flush magnitudes below 2^-14: a linear colour under 6.1e-5 becomes 0.
  // sRGB's linear toe makes that 12.92 x 6.1e-5 = 0.2 steps on screen (gamma 2 made it
  // sqrt(6.1e-5) = 2 steps).
  SubnormalMode flush(Subnormals::Flush);
  ToonConstants t = toonConstants(0.5, 0.5, 1, 4);
  float worst = 0;
  for (int a = 0; a <= 255; ++a)
    for (int i = 0; i <= 400; ++i) {
      float nDotL = -1.0f + static_cast<float>(i) / 200.0f;
      float albedo = srgbToLinear(a);
      worst = std::fmax(worst, displayError(toonPixel<Half>(t, nDotL, albedo, 1.0f),
                                            toonPixel<float>(t, nDotL, albedo, 1.0f)));
    }
  std::printf("toon with flushed fp16 subnormals: max error %.5f (%.2f steps)\n", worst,
              worst * 255);
  EXPECT_LT(worst, kStep);
}

TEST(MediumpEmulation, SsaoApplyStaysWithinOneStep) {
  for (int blur : {1, 2, 4, 8, 16}) {
    float worst = 0;
    for (int k = 0; k <= 255; ++k)
      for (int colour : {255, 200, 128, 3})
        for (float intensity : {1.0f, 0.5f, 10.0f}) {
          std::vector<float> taps(static_cast<std::size_t>(blur * blur));
          for (std::size_t i = 0; i < taps.size(); ++i)
            taps[i] = static_cast<float>(k) / 255.0f * (i % 3 ? 1.0f : 0.5f);
          float c = static_cast<float>(colour) / 255.0f;
          worst = std::fmax(worst, displayError(ssaoApply<Half>(taps, c, intensity),
                                                ssaoApply<float>(taps, c, intensity)));
        }
    std::printf("ssao apply blur %d: max fp16 error %.5f (%.2f steps)\n", blur, worst, worst * 255);
    EXPECT_LT(worst, kStep) << "blur " << blur;
  }
}

TEST(MediumpEmulation, DofBlurAndComposeStayWithinOneStep) {
  // Gaussian taps as jcfc folds them: centre + pairs, weights summing to 1 (sigma up to 32).
  for (float sigma : {1.0f, 4.0f, 16.0f, 32.0f}) {
    int radius = static_cast<int>(std::ceil(3 * sigma));
    std::vector<std::array<float, 2>> taps{{0, 1}};
    double total = 1;
    for (int i = 1; i <= radius; ++i) {
      double w = std::exp(-0.5 * i * i / (sigma * sigma));
      taps.push_back({static_cast<float>(i), static_cast<float>(w)});
      total += 2 * w;
    }
    for (auto& t : taps) t[1] = static_cast<float>(t[1] / total);
    float worst = 0;
    for (int k = 0; k <= 255; ++k) {
      std::vector<float> texels(2 * taps.size() - 1);
      for (std::size_t i = 0; i < texels.size(); ++i)
        texels[i] = static_cast<float>((k + 37 * static_cast<int>(i)) % 256) / 255.0f;
      worst =
          std::fmax(worst, displayError(dofBlur<Half>(texels, taps), dofBlur<float>(texels, taps)));
    }
    std::printf("dof blur sigma %g (%zu taps): max fp16 error %.5f (%.2f steps)\n", sigma,
                taps.size(), worst, worst * 255);
    EXPECT_LT(worst, kStep) << "sigma " << sigma;
  }
  float worst = 0;
  for (int alpha = 0; alpha <= 255; ++alpha)
    for (int rgb = 0; rgb <= alpha; rgb += 3)
      for (int sharp : {0, 100, 255})
        for (float w : {0.0f, 0.3f, 0.77f, 1.0f}) {
          float a = static_cast<float>(alpha) / 255.0f, c = static_cast<float>(rgb) / 255.0f;
          float s = static_cast<float>(sharp) / 255.0f;
          worst = std::fmax(
              worst, displayError(dofCompose<Half>(s, c, a, w), dofCompose<float>(s, c, a, w)));
        }
  std::printf("dof compose: max fp16 error %.5f (%.2f steps)\n", worst, worst * 255);
  EXPECT_LT(worst, kStep);
}

}  // namespace
}  // namespace jcf::stability
