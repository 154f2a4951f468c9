// SSAO (shader_src/post/ssao.frag + ssao_apply.frag) against ray-traced ambient occlusion
// (reference/ambient_occlusion.h): the occlusion the GPU applied, read back as
// 1 - output / scene colour, against 512 cosine-weighted rays per pixel within the same radius.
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

// The default: 16 samples, 4x4 blur, full resolution. Measured RMSE 0.124 on this scene (4
// samples unblurred 0.159, 64 samples 0.117: the rest is the method, not its noise; see
// docs/accuracy.md). The limit 0.15 leaves room for rounding, not for a broken SSAO.
TEST_F(SsaoAccuracy, DefaultSamplesAreWithinTheStatedRmse) {
  ErrorStats e = ssaoError(16, 4, "full");
  EXPECT_GT(e.pixels, static_cast<std::size_t>(kSize * kSize / 5));
  EXPECT_LT(e.rmse, 0.15);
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
