// SSAO (shader_src/post/ssao.frag + ssao_apply.frag) against ray-traced ambient occlusion
// (reference/ambient_occlusion.h): the occlusion the GPU applied, read back as
// 1 - output / scene colour, against 512 cosine-weighted rays per pixel within the same radius.
#include <algorithm>
#include <cstdio>

#include "jcf/reference/ambient_occlusion.h"
#include "jcf/reference/image_error.h"
#include "jcf/reference/post_readback.h"
#include "post_fixture.h"
#include "post_scene.h"

namespace jcf::accuracy {
namespace {

using reference::ErrorStats;

constexpr double kTolerance = 0.1;  // "over tolerance": applied occlusion off by more than 0.1

class SsaoAccuracy : public PostAccuracy {
 protected:
  ErrorStats ssaoError(int samples, int blur, const char* resolution) {
    std::string ao = R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"samples": )" +
                     std::to_string(samples) + R"(, "blur": )" + std::to_string(blur) +
                     R"(, "resolution": ")" + resolution + R"("}})";
    auto renderer = rendererFor(latticeConfig(ao, R"(["ao"])"));
    if (!renderer) return {};
    render::Scene scene = latticeScene();
    EXPECT_EQ(renderer->render(scene), "");
    reference::AppliedOcclusion applied = reference::appliedOcclusion(*renderer);
    const reference::AoImage& truth = groundTruth();
    std::vector<std::uint8_t> mask(truth.hit.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = truth.hit[i] && applied.valid[i];
    ErrorStats e = reference::compareScalar(applied.occlusion, truth.occlusion, mask, kTolerance);
    std::printf("ssao %3d samples blur %d %s: RMSE %.4f max %.3f over %.2f: %.3f (%zu px)\n",
                samples, blur, resolution, e.rmse, e.maxError, kTolerance, e.shareOver, e.pixels);
    return e;
  }

  // Computed once: every SSAO variant is held against the same image.
  const reference::AoImage& groundTruth() {
    static const reference::AoImage truth = [] {
      bundle::Bundle sharp = jcf::testing::compileText(latticeConfig("", "[]")).bundle;
      render::Scene scene = latticeScene();
      auto camera = reference::PixelCamera::frame(sharp.camera, scene, kSize, kSize);
      auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
      reference::AoOptions options;
      options.rays = 512;
      options.radius = 1.0;  // the JCF default radius the configs above use
      return reference::referenceAmbientOcclusion(tracer, camera, options);
    }();
    return truth;
  }
};

TEST_F(SsaoAccuracy, GroundTruthHasOcclusionToMeasure) {
  const auto& truth = groundTruth();
  double sum = 0, covered = 0;
  for (std::size_t i = 0; i < truth.hit.size(); ++i)
    if (truth.hit[i]) {
      sum += truth.occlusion[i];
      ++covered;
    }
  EXPECT_GT(covered, kSize * kSize / 5) << "the lattice covers a good part of the image";
  EXPECT_GT(sum / covered, 0.05) << "the lattice's crevices are occluded";
}

// The default: 16 samples, 4x4 blur, full resolution. Measured RMSE 0.0726 on this scene (4
// samples unblurred 0.114, 64 samples 0.066: the rest is the method, not its noise; see
// docs/accuracy.md). Before the cosine-weighted tangent-frame kernel, the range falloff and the
// depth- and normal-aware blur it was 0.124. The limit 0.085 leaves room for rounding and
// drivers, not for a return to the box blur or the old kernel.
TEST_F(SsaoAccuracy, DefaultSamplesAreWithinTheStatedRmse) {
  ErrorStats e = ssaoError(16, 4, "full");
  EXPECT_GT(e.pixels, static_cast<std::size_t>(kSize * kSize / 5));
  EXPECT_LT(e.rmse, 0.085);
}

// The halo: the blurred AO of a surface was multiplied onto the background beside its
// silhouette (up to 86 levels at intensity 3). Only pixels with a surface are darkened now:
// background (no ray-traced hit, and the colour of the background without SSAO) stays exact.
TEST_F(SsaoAccuracy, BackgroundBesideSilhouettesKeepsItsColour) {
  render::Scene scene = latticeScene();
  auto sharp = rendererFor(latticeConfig("", "[]", false));
  ASSERT_NE(sharp, nullptr);
  ASSERT_EQ(sharp->render(scene), "");
  const std::vector<std::uint8_t> before = sharp->readOutput();
  const auto& truth = groundTruth();
  for (const char* variant :
       {R"("blur": 0)", R"("blur": 4)", R"("blur": 16, "resolution": "half")"}) {
    auto ao = rendererFor(
        latticeConfig(R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"intensity": 3, )" +
                          std::string(variant) + "}}",
                      R"(["ao"])", false));
    ASSERT_NE(ao, nullptr);
    ASSERT_EQ(ao->render(scene), "");
    const std::vector<std::uint8_t> after = ao->readOutput();
    std::size_t background = 0, changed = 0, surfaceDarkened = 0;
    for (std::size_t i = 0; i < truth.hit.size(); ++i) {
      const std::uint8_t* b = &before[4 * i];
      const std::uint8_t* a = &after[4 * i];
      const bool isBackground = !truth.hit[i] && b[0] == 110 && b[1] == 110 && b[2] == 120;
      const bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
      background += isBackground;
      changed += isBackground && !same;
      surfaceDarkened += truth.hit[i] && a[0] + a[1] + a[2] < b[0] + b[1] + b[2];
    }
    EXPECT_GT(background, static_cast<std::size_t>(kSize * kSize / 5)) << variant;
    EXPECT_EQ(changed, 0u) << variant << ": background pixels darkened by SSAO";
    EXPECT_GT(surfaceDarkened, 100u) << variant << ": the surfaces still get their occlusion";
  }
}

// The blur is depth- and normal-aware. Head-on, a big atom 5 A in front of a wall of touching
// atoms: nothing lies within the radius of the atom to occlude it, while the wall's crevices
// beside its silhouette are occluded. A box blur carried the wall's occlusion onto the atom's
// rim and the atom's zeros onto the wall beside it; now neither surface lends the other its
// occlusion: on both sides of the silhouette the blurred AO stays what the unblurred AO is
// there, up to the noise the blur takes out.
TEST_F(SsaoAccuracy, BlurKeepsEachSideOfADepthDiscontinuityItsOwnOcclusion) {
  const std::string headOn = "[0, 0, -1]";
  render::Scene scene = foregroundScene();
  // Which pixels are the near atom (yellow in the coloured render) and which the wall.
  auto coloured = rendererFor(latticeConfig("", "[]", false, headOn));
  ASSERT_NE(coloured, nullptr);
  ASSERT_EQ(coloured->render(scene), "");
  const std::vector<std::uint8_t> rgb = coloured->readOutput();
  std::vector<int> kind(kSize * kSize);  // 0 background, 1 near atom, 2 wall
  for (int i = 0; i < kSize * kSize; ++i) {
    const std::uint8_t* c = &rgb[4 * static_cast<std::size_t>(i)];
    const bool background = c[0] == 110 && c[1] == 110 && c[2] == 120;
    const bool yellow = c[0] > c[2] + 60 && c[1] > c[2] + 40;
    kind[i] = background ? 0 : yellow ? 1 : 2;
  }
  // The rims: pixels of one surface within 2 px of the other's.
  auto besideOther = [&](int i) {
    const int x = i % kSize, y = i / kSize;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= kSize || yy >= kSize) continue;
        const int k = kind[yy * kSize + xx];
        if (k != 0 && k != kind[i]) return true;
      }
    return false;
  };
  auto occlusion = [&](int blur) {
    auto r = rendererFor(
        latticeConfig(R"(, {"name": "ao", "shader": "ssaoPost", "properties": {"blur": )" +
                          std::to_string(blur) + "}}",
                      R"(["ao"])", true, headOn));
    EXPECT_NE(r, nullptr);
    if (!r) return reference::AppliedOcclusion{};
    EXPECT_EQ(r->render(scene), "");
    return reference::appliedOcclusion(*r);
  };
  const reference::AppliedOcclusion sharp = occlusion(0), blurred = occlusion(4);
  ASSERT_EQ(sharp.occlusion.size(), kind.size());
  ASSERT_EQ(blurred.occlusion.size(), kind.size());
  // A blurred rim pixel is a mean of unblurred pixels of its own surface in the 5 x 5 window
  // (the taps reach 2 px), so it lies within their range; 0.015 covers the 1/255 steps of the
  // AO buffers and of the read-back colour.
  constexpr double kRounding = 0.015;
  std::size_t rim[3] = {}, outside[3] = {};
  double took[3] = {};
  for (int i = 0; i < kSize * kSize; ++i) {
    if (kind[i] == 0 || !besideOther(i) || !sharp.valid[i] || !blurred.valid[i]) continue;
    double lo = 1, hi = 0;
    const int x = i % kSize, y = i / kSize;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= kSize || yy >= kSize) continue;
        const int j = yy * kSize + xx;
        if (kind[j] != kind[i] || !sharp.valid[j]) continue;
        lo = std::min(lo, sharp.occlusion[j]);
        hi = std::max(hi, sharp.occlusion[j]);
      }
    const double b = blurred.occlusion[i];
    ++rim[kind[i]];
    if (b < lo - kRounding || b > hi + kRounding) {
      ++outside[kind[i]];
      took[kind[i]] = std::max(took[kind[i]], std::max(lo - b, b - hi));
    }
  }
  std::printf("near atom's rim: %zu of %zu px outside (up to %.3f); wall's: %zu of %zu (%.3f)\n",
              outside[1], rim[1], took[1], outside[2], rim[2], took[2]);
  ASSERT_GT(rim[1], 20u) << "the near atom's rim";
  ASSERT_GT(rim[2], 20u) << "the wall beside the silhouette";
  EXPECT_EQ(outside[1], 0u) << "the near atom took the wall's occlusion";
  EXPECT_EQ(outside[2], 0u) << "the wall took the near atom's (lack of) occlusion";
}

TEST_F(SsaoAccuracy, MoreSamplesAreNotWorseBeyondNoise) {
  ErrorStats few = ssaoError(4, 0, "full");
  ErrorStats many = ssaoError(64, 0, "full");
  EXPECT_LE(many.rmse, few.rmse + 0.01);
}

TEST_F(SsaoAccuracy, HalfResolutionStaysClose) {
  ErrorStats full = ssaoError(16, 4, "full");
  ErrorStats half = ssaoError(16, 4, "half");
  EXPECT_LT(half.rmse, full.rmse + 0.05);
}

}  // namespace
}  // namespace jcf::accuracy
