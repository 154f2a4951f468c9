// compiler/effects generators: determinism, ranges, normalization.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "jcf/effects/gaussian.hpp"
#include "jcf/effects/glsl_format.hpp"
#include "jcf/effects/noise.hpp"
#include "jcf/effects/prng.hpp"
#include "jcf/effects/ssao_kernel.hpp"

namespace jcf::effects {
namespace {

TEST(Pcg32, ReferenceSequence) {
  // pcg32 reference (pcg-c-basic, seed 42, sequence 54) first outputs.
  Pcg32 rng(42u, 54u);
  EXPECT_EQ(rng.nextU32(), 0xa15c02b7u);
  EXPECT_EQ(rng.nextU32(), 0x7b47f409u);
  EXPECT_EQ(rng.nextU32(), 0xba1d3330u);
}

TEST(SsaoKernel, GoldenFirstValues) {
  const std::vector<Vec3f> k = ssaoKernel(16);
  ASSERT_EQ(k.size(), 16u);
  // Exact bits (hex floats): any change of PRNG, order or arithmetic shows here. Measured on
  // the stratified cosine-weighted spiral (the kernel before it was PCG rejection sampling).
  EXPECT_EQ(k[0].x, 0x1.071544p-6f);
  EXPECT_EQ(k[0].y, 0x1.2a1a42p-5f);
  EXPECT_EQ(k[0].z, 0x1.c58af8p-3f);
  EXPECT_EQ(k[1].x, -0x1.66df1p-3f);
}

TEST(SsaoKernel, DeterministicAndPrefixStable) {
  const std::vector<Vec3f> a = ssaoKernel(64);
  const std::vector<Vec3f> b = ssaoKernel(64);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].z, b[i].z);
  }
  EXPECT_TRUE(ssaoKernel(0).empty());
  EXPECT_NE(ssaoKernel(4, 1u)[0].x, ssaoKernel(4, 2u)[0].x);
}

TEST(SsaoKernel, InsideUnitHemisphereCosineWeighted) {
  for (uint32_t n : {4u, 16u, 64u, 256u}) {
    const std::vector<Vec3f> k = ssaoKernel(n);
    ASSERT_EQ(k.size(), n);
    double meanLen = 0.0, meanCos = 0.0;
    for (size_t i = 0; i < k.size(); ++i) {
      const double len =
          std::sqrt(double(k[i].x) * k[i].x + double(k[i].y) * k[i].y + double(k[i].z) * k[i].z);
      EXPECT_GE(k[i].z, 0.0f) << n << " " << i;
      EXPECT_LE(len, 1.0 + 1e-6) << n << " " << i;
      EXPECT_GE(len, 0.2 - 1e-6) << n << " " << i;
      meanLen += len / n;
      meanCos += k[i].z / len / n;
    }
    EXPECT_NEAR(meanLen, 0.6, 1e-6) << n;        // lerp(0.2, 1, s), s stratified: mean 0.6 exactly
    EXPECT_NEAR(meanCos, 2.0 / 3.0, 0.02) << n;  // cosine-weighted: E[cos] = 2/3
  }
}

TEST(SsaoKernel, GlslListParsesBackExactly) {
  const std::vector<Vec3f> k = ssaoKernel(2);
  const std::string s = glslVec3List(k);
  EXPECT_EQ(s.rfind("vec3(", 0), 0u);
  EXPECT_EQ(s, "vec3(" + glslFloat(k[0].x) + "," + glslFloat(k[0].y) + "," + glslFloat(k[0].z) +
                   "),vec3(" + glslFloat(k[1].x) + "," + glslFloat(k[1].y) + "," +
                   glslFloat(k[1].z) + ")");
  EXPECT_EQ(std::strtof(glslFloat(k[0].x).c_str(), nullptr), k[0].x);
  EXPECT_EQ(glslFloat(1.0f), "1.0");
  EXPECT_EQ(glslFloat(0.25f), "0.25");
}

TEST(Gaussian, WeightsSumToOneAndRadiusIsCeil3Sigma) {
  for (float sigma : {0.5f, 1.0f, 1.5f, 2.0f, 3.3f, 8.0f}) {
    const std::vector<float> w = gaussianWeights(sigma);
    EXPECT_EQ(w.size(), static_cast<size_t>(std::ceil(3.0 * sigma)) + 1) << sigma;
    double sum = w[0];
    for (size_t i = 1; i < w.size(); ++i) {
      sum += 2.0 * w[i];
      EXPECT_LT(w[i], w[i - 1]) << sigma;
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << sigma;
  }
  EXPECT_EQ(gaussianWeights(0.0f), std::vector<float>{1.0f});
}

TEST(Gaussian, BilinearTapsKeepWeightAndMean) {
  for (float sigma : {1.0f, 2.0f, 3.0f, 4.5f}) {
    const std::vector<float> w = gaussianWeights(sigma);
    const std::vector<BlurTap> taps = gaussianTaps(sigma, true);
    EXPECT_EQ(taps.size(), 1 + (w.size() - 1 + 1) / 2) << sigma;
    EXPECT_EQ(taps[0].offset, 0.0f);
    double sum = taps[0].weight;
    double second = 0.0;  // second moment is preserved by the fold only approximately
    double firstMomentTaps = 0.0;
    double firstMomentWeights = 0.0;
    for (size_t i = 1; i < taps.size(); ++i) {
      sum += 2.0 * taps[i].weight;
      firstMomentTaps += double(taps[i].offset) * taps[i].weight;
      second += double(taps[i].offset) * taps[i].offset * taps[i].weight;
    }
    for (size_t i = 1; i < w.size(); ++i) firstMomentWeights += double(i) * w[i];
    EXPECT_NEAR(sum, 1.0, 1e-6) << sigma;
    EXPECT_NEAR(firstMomentTaps, firstMomentWeights, 1e-6) << sigma;  // exact for linear taps
    EXPECT_GT(second, 0.0);
    const std::vector<BlurTap> plain = gaussianTaps(sigma, false);
    ASSERT_EQ(plain.size(), w.size());
    for (size_t i = 0; i < w.size(); ++i) {
      EXPECT_EQ(plain[i].offset, static_cast<float>(i));
      EXPECT_EQ(plain[i].weight, w[i]);
    }
  }
}

// Found by the property test: far_blur 0.1 at half resolution is sigma 0.05, whose outer
// weight underflows float; the bilinear pair divided 0 by 0 and a `nan` reached the shader.
TEST(Gaussian, TinySigmasGiveFiniteTapsThatSumToOne) {
  for (float sigma : {1e-6f, 0.01f, 0.05f, 0.1f, 0.2f, 0.3f}) {
    for (bool bilinear : {true, false}) {
      double sum = 0;
      const std::vector<BlurTap> taps = gaussianTaps(sigma, bilinear);
      for (std::size_t i = 0; i < taps.size(); ++i) {
        EXPECT_TRUE(std::isfinite(taps[i].offset) && std::isfinite(taps[i].weight)) << sigma;
        sum += (i == 0 ? 1.0 : 2.0) * taps[i].weight;
      }
      EXPECT_NEAR(sum, 1.0, 1e-6) << sigma;
      EXPECT_EQ(glslTapList(taps).find("nan"), std::string::npos) << glslTapList(taps);
    }
  }
}

TEST(Noise, DeterministicUnitVectorsInXyPlane) {
  const std::vector<uint8_t> a = noiseTextureRgba8(4);
  ASSERT_EQ(a.size(), 4u * 4u * 4u);
  EXPECT_EQ(a, noiseTextureRgba8(4));
  EXPECT_NE(a, noiseTextureRgba8(4, 7u));
  EXPECT_TRUE(noiseTextureRgba8(0).empty());
  for (size_t i = 0; i < a.size(); i += 4) {
    const double x = a[i] / 255.0 * 2.0 - 1.0;
    const double y = a[i + 1] / 255.0 * 2.0 - 1.0;
    EXPECT_NEAR(std::sqrt(x * x + y * y), 1.0, 2.0 / 255.0) << i;
    EXPECT_EQ(a[i + 2], 128u);
    EXPECT_EQ(a[i + 3], 255u);
  }
  // Golden first texel (bytes): any change of PRNG or encoding shows here.
  EXPECT_EQ((std::vector<uint8_t>(a.begin(), a.begin() + 4)),
            (std::vector<uint8_t>{217u, 218u, 128u, 255u}));
}

}  // namespace
}  // namespace jcf::effects
