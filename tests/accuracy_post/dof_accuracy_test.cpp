// Five-layer depth of field (shader_src/post/dof_*.frag) against the accumulation-buffer thin
// lens its layer borders and blur sizes imply (reference/depth_of_field.h,
// accumulation_buffer.h), on 64 x 64 frames of the lattice.
#include <cmath>
#include <cstdio>

#include "jcf/reference/accumulation_buffer.h"
#include "jcf/reference/image_error.h"
#include "jcf/reference/near_band.h"
#include "post_fixture.h"
#include "post_scene.h"

namespace jcf::accuracy {
namespace {

using reference::ErrorStats;

constexpr double kTolerance = 0.05;  // colour error (RMS of RGB, display-encoded 0..1)
constexpr const char* kLatticeDirection = "[-1, -0.8, -1.3]";
constexpr const char* kHeadOn = "[0, 0, -1]";  // foregroundScene()'s camera

class DofAccuracy : public PostAccuracy {
 protected:
  // The thin-lens reference for `layers` with `samples` aperture points (the lattice, or
  // `scene` seen along `direction`).
  reference::ColorImage truth(const reference::DofLayers& layers, int samples,
                              const render::Scene& scene = latticeScene(true),
                              const std::string& direction = kLatticeDirection) {
    auto sharp = rendererFor(latticeConfig("", "[]", false, direction));
    if (!sharp) return {};
    render::FrameCamera camera = render::frameScene(lastBundle().camera, scene, 1.0f);
    reference::ThinLens lens = reference::thinLensFor(layers, camera.nearPlane, camera.farPlane,
                                                      camera.projScale[1], kSize);
    std::string error;
    reference::ColorImage image =
        reference::accumulateThinLens(*sharp, scene, lens, samples, error);
    EXPECT_EQ(error, "");
    return image;
  }
  reference::ColorImage render(const std::string& jcf,
                               const render::Scene& scene = latticeScene(true)) {
    auto renderer = rendererFor(jcf);
    if (!renderer) return {};
    EXPECT_EQ(renderer->render(scene), "");
    return reference::colorImageOf(renderer->readOutputImage());
  }
  // 1 where the pinhole's nearest hit lies in front of normalized depth `t` (the last bundle's
  // camera framing `scene`).
  std::vector<std::uint8_t> inFrontOf(double t, const render::Scene& scene) const {
    auto camera = reference::PixelCamera::frame(lastBundle().camera, scene, kSize, kSize);
    auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
    return reference::nearLayerPixels(camera, tracer, t);
  }
  static std::string dofConfig(const reference::DofLayers& l, const char* resolution,
                               const std::string& direction = kLatticeDirection) {
    char properties[256];
    std::snprintf(
        properties, sizeof properties,
        R"("layers": [%g, %g, %g, %g], "near_blur": %g, "far_blur": %g, "resolution": "%s")",
        l.borders[0], l.borders[1], l.borders[2], l.borders[3], l.nearBlur, l.farBlur, resolution);
    return latticeConfig(std::string(R"(, {"name": "dof", "shader": "dofPost", "properties": {)") +
                             properties + "}}",
                         R"(["dof"])", false, direction);
  }
  static ErrorStats report(const char* what, const reference::ColorImage& image,
                           const reference::ColorImage& reference,
                           const std::vector<std::uint8_t>& mask = {}) {
    ErrorStats e = reference::compareRgb(image.rgb, reference.rgb, mask, kTolerance);
    std::printf("%s: RMSE %.4f max %.3f over %.2f: %.3f\n", what, e.rmse, e.maxError, kTolerance,
                e.shareOver);
    return e;
  }
};

// Measured on this scene (docs/accuracy.md): far layer only [0, 0, 0.3, 0.5], sigma 2 px
// (the paper's [0, 0, 0.7, 0.9] leaves this small molecule entirely in focus): RMSE 0.044
// against the thin lens, the sharp image 0.069; near and far [0.1, 0.2, 0.35, 0.5]: 0.036
// against 0.059 (0.038 with the former near compose). The limit 0.06 fails a DoF that blurs the
// wrong layer or not at all.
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

// Focus-layer pixels (TR1 <= t <= TR2 at the pinhole) beyond the near layer's reach: the far
// layer must not bleed over them, nor the near layer spread that far.
std::vector<std::uint8_t> untouchedFocus(const std::vector<std::uint8_t>& beforeTr1,
                                         const std::vector<std::uint8_t>& upToTr2,
                                         double nearSigma) {
  // The near Gaussian reaches ceil(3 sigma) texels, bilinear-folded taps one more.
  int reach = static_cast<int>(std::ceil(3 * nearSigma)) + 2;
  std::vector<std::uint8_t> reached = reference::borderBand(beforeTr1, kSize, kSize, reach);
  std::vector<std::uint8_t> out(beforeTr1.size(), 0);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = upToTr2[i] && !beforeTr1[i] && !reached[i] ? 1 : 0;
  return out;
}

TEST_F(DofAccuracy, FarLayerDoesNotBleedOverTheFocusLayer) {
  reference::DofLayers layers{{0.1, 0.2, 0.35, 0.5}, 2, 2};
  reference::ColorImage sharp = render(latticeConfig("", "[]", false));
  reference::ColorImage fiveLayer = render(dofConfig(layers, "full"));
  render::Scene scene = latticeScene(true);
  // t <= TR2: in front of TR2 plus a hair (the GPU tests t > TR2 in fp32).
  auto focus = untouchedFocus(inFrontOf(layers.borders[1], scene),
                              inFrontOf(layers.borders[2] + 1e-6, scene), layers.nearBlur);
  ErrorStats e = report("focus pixels, five-layer vs sharp", fiveLayer, sharp, focus);
  EXPECT_GT(e.pixels, 100u);
  EXPECT_LE(e.maxError, 1.5 / 255) << "far or near colour over sharp focus pixels";
}

// A foreground atom in the near layer over the in-focus wall of foregroundScene(), seen
// head-on: the near layer's silhouette over a sharp, textured background. Measured on the
// whole image and on the band of 2 sigma (the CoC radius) either side of the silhouette,
// where the lens spreads the blurred atom over the wall and lets the wall show through the
// atom's rim. The compose with the near layer's complement behind its rim beat the former
// compose (the near layer's own pixels opaque: a hard inner edge) by 0.011-0.018 in the band
// when both encoded with gamma 2 (docs/accuracy.md); since the layers are sRGB storage the
// blurs average light, as the lens does, and the figures are pinned at what that measures. It
// must also beat the sharp image.
TEST_F(DofAccuracy, NearLayerSilhouetteSpreadsLikeTheLens) {
  struct Case {
    const char* name;
    reference::DofLayers layers;
    const char* resolution;
    double bandBound, wholeBound;  // RMSE: measured (blurring light) + 0.005 / + 0.002
  };
  const Case cases[] = {
      {"near only, sigma 2", {{0.25, 0.4, 1, 1}, 2, 2}, "full", 0.076, 0.033},
      {"near + far, sigma 2", {{0.25, 0.4, 0.75, 0.9}, 2, 2}, "full", 0.104, 0.055},
      {"near only, sigma 3, half", {{0.25, 0.4, 1, 1}, 3, 3}, "half", 0.078, 0.040},
  };
  const render::Scene scene = foregroundScene();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    reference::ColorImage lens = truth(c.layers, 64, scene, kHeadOn);
    std::vector<std::uint8_t> near = inFrontOf(c.layers.borders[1], scene);
    int radius = static_cast<int>(std::ceil(2 * c.layers.nearBlur));
    std::vector<std::uint8_t> band = reference::borderBand(near, kSize, kSize, radius);
    reference::ColorImage fiveLayer = render(dofConfig(c.layers, c.resolution, kHeadOn), scene);
    reference::ColorImage sharp = render(latticeConfig("", "[]", false, kHeadOn), scene);
    std::printf("%s\n", c.name);
    ErrorStats bandNew = report("  five-layer, silhouette band", fiveLayer, lens, band);
    ErrorStats bandSharp = report("  sharp, silhouette band", sharp, lens, band);
    ErrorStats allNew = report("  five-layer, whole image", fiveLayer, lens);
    ErrorStats allSharp = report("  sharp, whole image", sharp, lens);
    EXPECT_GT(bandNew.pixels, 300u) << "the atom's silhouette band";
    // Measured: band 0.071 / 0.099 / 0.073, whole image 0.031 / 0.053 / 0.038.
    EXPECT_LT(bandNew.rmse, c.bandBound) << "the rim must soften on both sides";
    EXPECT_LT(bandNew.rmse, bandSharp.rmse - 0.03);
    EXPECT_LT(allNew.rmse, c.wholeBound);
    EXPECT_LT(allNew.rmse, allSharp.rmse - 0.008);
    auto focus =
        untouchedFocus(near, inFrontOf(c.layers.borders[2] + 1e-6, scene), c.layers.nearBlur);
    ErrorStats untouched = report("  focus pixels, five-layer vs sharp", fiveLayer, sharp, focus);
    EXPECT_LE(untouched.maxError, 1.5 / 255);
  }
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
