// Five-layer depth of field (shader_src/post/dof_*.frag) against the accumulation-buffer thin
// lens its layer borders and blur sizes imply (reference/depth_of_field.h,
// accumulation_buffer.h), on 64 x 64 frames of the lattice.
#include <cstdio>

#include "jcf/reference/accumulation_buffer.h"
#include "jcf/reference/image_error.h"
#include "post_fixture.h"
#include "post_scene.h"

namespace jcf::accuracy {
namespace {

using reference::ErrorStats;

constexpr double kTolerance = 0.05;  // colour error (RMS of RGB, display-encoded 0..1)

class DofAccuracy : public PostAccuracy {
 protected:
  // The thin-lens reference for `layers` with `samples` aperture points.
  reference::ColorImage truth(const reference::DofLayers& layers, int samples) {
    auto sharp = rendererFor(latticeConfig("", "[]", false));
    if (!sharp) return {};
    render::Scene scene = latticeScene(true);
    render::FrameCamera camera = render::frameScene(lastBundle().camera, scene, 1.0f);
    reference::ThinLens lens = reference::thinLensFor(layers, camera.nearPlane, camera.farPlane,
                                                      camera.projScale[1], kSize);
    std::string error;
    reference::ColorImage image =
        reference::accumulateThinLens(*sharp, scene, lens, samples, error);
    EXPECT_EQ(error, "");
    return image;
  }
  reference::ColorImage render(const std::string& jcf) {
    auto renderer = rendererFor(jcf);
    if (!renderer) return {};
    EXPECT_EQ(renderer->render(latticeScene(true)), "");
    return reference::colorImageOf(renderer->readOutputImage());
  }
  static std::string dofConfig(const reference::DofLayers& l, const char* resolution) {
    char properties[256];
    std::snprintf(
        properties, sizeof properties,
        R"("layers": [%g, %g, %g, %g], "near_blur": %g, "far_blur": %g, "resolution": "%s")",
        l.borders[0], l.borders[1], l.borders[2], l.borders[3], l.nearBlur, l.farBlur, resolution);
    return latticeConfig(std::string(R"(, {"name": "dof", "shader": "dofPost", "properties": {)") +
                             properties + "}}",
                         R"(["dof"])", false);
  }
  static ErrorStats report(const char* what, const reference::ColorImage& image,
                           const reference::ColorImage& reference) {
    ErrorStats e = reference::compareRgb(image.rgb, reference.rgb, {}, kTolerance);
    std::printf("%s: RMSE %.4f max %.3f over %.2f: %.3f\n", what, e.rmse, e.maxError, kTolerance,
                e.shareOver);
    return e;
  }
};

// Measured on this scene (docs/accuracy.md): far layer only [0, 0, 0.3, 0.5], sigma 2 px
// (the paper's [0, 0, 0.7, 0.9] leaves this small molecule entirely in focus): RMSE 0.044
// against the thin lens, the sharp image 0.069; near and far [0.1, 0.2, 0.35, 0.5]: 0.038
// against 0.059. The limit 0.06 fails a DoF that blurs the wrong layer or not at all.
constexpr double kDofRmse = 0.06;

TEST_F(DofAccuracy, FarLayerIsWithinTheStatedErrorOfTheThinLens) {
  reference::DofLayers layers{{0, 0, 0.3, 0.5}, 2, 2};
  reference::ColorImage lens = truth(layers, 64);
  ErrorStats fiveLayer = report("five-layer far", render(dofConfig(layers, "full")), lens);
  ErrorStats sharp = report("sharp (no DoF)", render(latticeConfig("", "[]", false)), lens);
  EXPECT_LT(fiveLayer.rmse, kDofRmse);
  EXPECT_LT(fiveLayer.rmse, sharp.rmse - 0.01) << "closer to the lens than no blur at all";
}

TEST_F(DofAccuracy, NearAndFarLayersAreWithinTheStatedError) {
  reference::DofLayers layers{{0.1, 0.2, 0.35, 0.5}, 2, 2};
  reference::ColorImage lens = truth(layers, 64);
  ErrorStats fiveLayer = report("five-layer near+far", render(dofConfig(layers, "full")), lens);
  ErrorStats sharp = report("sharp (no DoF)", render(latticeConfig("", "[]", false)), lens);
  EXPECT_LT(fiveLayer.rmse, kDofRmse);
  EXPECT_LT(fiveLayer.rmse, sharp.rmse - 0.01);
}

// Sanity of the reference: more aperture samples converge (32 vs 128 differ by far less than
// the method's error), and the half-resolution layers stay near the full-resolution ones.
TEST_F(DofAccuracy, ReferenceConvergesAndHalfResolutionStaysClose) {
  reference::DofLayers layers{{0, 0, 0.3, 0.5}, 2, 2};
  reference::ColorImage fine = truth(layers, 128);
  ErrorStats coarse = report("reference 32 vs 128 samples", truth(layers, 32), fine);
  ErrorStats full = report("five-layer full vs 128", render(dofConfig(layers, "full")), fine);
  ErrorStats half = report("five-layer half vs 128", render(dofConfig(layers, "half")), fine);
  EXPECT_LT(coarse.rmse, 0.25 * full.rmse);
  EXPECT_LT(half.rmse, full.rmse + 0.02);
}

}  // namespace
}  // namespace jcf::accuracy
