// MSAA against a 16x supersampled render (docs/accuracy.md "Anti-aliasing"): the same bundle
// single-sampled at 4x the width and height, each 4 x 4 block averaged. On the pixels where
// that block is not uniform (silhouettes, intersections, outlines) 4x MSAA with the impostors'
// edge coverage must come much closer than no MSAA; elsewhere it must change nothing; and the
// picture stays opaque (the coverage alpha never reaches the output).
#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "jcf/reference/image_error.h"
#include "jcf/reference/supersampled.h"
#include "post_fixture.h"
#include "post_scene.h"

namespace jcf::accuracy {
namespace {

using reference::ErrorStats;

constexpr int kFactor = 4;         // 16 samples per pixel in the reference
constexpr int kEdgeThreshold = 8;  // of 255: a block spanning more is an edge pixel
constexpr double kTolerance = 0.05;

std::string withMsaa(std::string jcf, int samples) {
  const std::string camera = "\"camera\": {";
  jcf.insert(jcf.find(camera) + camera.size(), "\"msaa\": " + std::to_string(samples) + ", ");
  return jcf;
}

// Basic shading of the coloured lattice (silhouettes against grey, bonds meeting spheres).
std::string basicLattice() { return latticeConfig("", "[]", false); }

// Toon with an inverted-hull outline and n.v outline: three kinds of edges.
std::string toonLattice() {
  return R"({"camera": {"bgcolor": [250, 250, 250], "fov": 40, "margin": 1.1,
                       "direction": [-1, -0.8, -1.3]},
  "mapping": {"atom": "t", "connector": "t", "post_effects": []},
  "shaders": [{"name": "t", "shader": "toon", "properties": {"steps": 3, "hull_size": 0.15,
               "outline_bias": 0.25, "color": [20, 20, 30]}}],
  "lights": [{"type": "directional", "position": [-1, 1, 1]}]})";
}

struct EdgeErrors {
  ErrorStats edges, interior;
  bool opaque = true;
};

class MsaaAccuracy : public PostAccuracy {
 protected:
  void SetUp() override {
    PostAccuracy::SetUp();
    scene_ = latticeScene(true);
  }

  reference::SupersampledImage supersampled(const std::string& jcf) {
    std::string error;
    auto out = reference::renderSupersampled(testing::compileText(withMsaa(jcf, 1)).bundle, scene_,
                                             kSize, kSize, kFactor, kEdgeThreshold, error);
    EXPECT_EQ(error, "");
    return out;
  }

  EdgeErrors errorsAt(const std::string& jcf, int samples,
                      const reference::SupersampledImage& ref) {
    EdgeErrors e;
    auto renderer = rendererFor(withMsaa(jcf, samples));
    if (!renderer) return e;
    EXPECT_EQ(renderer->render(scene_), "");
    const render::TargetImage out = renderer->readOutputImage();
    for (std::size_t i = 3; i < out.rgba.size(); i += 4) e.opaque = e.opaque && out.rgba[i] == 255;
    const reference::ColorImage image = reference::colorImageOf(out);
    std::vector<std::uint8_t> interior(ref.edges.size());
    for (std::size_t i = 0; i < interior.size(); ++i) interior[i] = ref.edges[i] ? 0 : 1;
    e.edges = reference::compareRgb(image.rgb, ref.image.rgb, ref.edges, kTolerance);
    e.interior = reference::compareRgb(image.rgb, ref.image.rgb, interior, kTolerance);
    return e;
  }

  // `bound4x`: the 4x edge RMSE; `share4x`: at most this share of the 1x edge RMSE.
  void expectAntiAliased(const std::string& jcf, double bound4x, double share4x) {
    const reference::SupersampledImage ref = supersampled(jcf);
    const EdgeErrors off = errorsAt(jcf, 1, ref), two = errorsAt(jcf, 2, ref),
                     four = errorsAt(jcf, 4, ref);
    std::printf("edge pixels %zu: RMSE 1x %.4f, 2x %.4f, 4x %.4f; interior %zu: %.4f, %.4f\n",
                off.edges.pixels, off.edges.rmse, two.edges.rmse, four.edges.rmse,
                off.interior.pixels, off.interior.rmse, four.interior.rmse);
    ASSERT_GT(off.edges.pixels, 100u) << "the scene has edges to anti-alias";
    // llvmpipe offers 4 samples only and rounds a request for 2 up (ES allows it): 2x draws
    // the 4x picture there; on hardware with 2 samples it lies between.
    EXPECT_LT(two.edges.rmse, off.edges.rmse);
    EXPECT_LE(four.edges.rmse, two.edges.rmse);
    EXPECT_LT(four.edges.rmse, bound4x);
    EXPECT_LT(four.edges.rmse, share4x * off.edges.rmse);
    // Away from edges MSAA shades once per pixel as before; what moves is the coverage ramp's
    // half pixel beside a silhouette (coarse derivatives), a few levels.
    EXPECT_LT(four.interior.rmse, off.interior.rmse + 0.01);
    EXPECT_TRUE(off.opaque && two.opaque && four.opaque) << "alpha below 255 in the output";
  }

  render::Scene scene_;
};

// Measured on llvmpipe against the reference averaged in light, with the resolve in light
// (sRGB storage and the present pass): edge RMSE 0.068 -> 0.033 (basic), 0.199 -> 0.134 (toon,
// whose band and n.v outline borders are shading edges no MSAA smooths; a near-white background
// with black outlines is where averaging light and averaging display values differ most).
// docs/accuracy.md "Anti-aliasing".
TEST_F(MsaaAccuracy, BasicSilhouettesAndIntersections) {
  expectAntiAliased(basicLattice(), 0.04, 0.6);
}

TEST_F(MsaaAccuracy, ToonWithHullAndOutlines) { expectAntiAliased(toonLattice(), 0.145, 0.75); }

// The last draw of a 4x frame without post effects is a multisampled surface pass: the frame
// still ends with alpha to coverage off, for whatever the app draws next.
TEST_F(MsaaAccuracy, AFrameLeavesAlphaToCoverageOff) {
  auto renderer = rendererFor(withMsaa(basicLattice(), 4));
  ASSERT_NE(renderer, nullptr);
  ASSERT_EQ(renderer->render(scene_), "");
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE), GL_FALSE);
}

// What the runtime gets for each count the JCF allows (ES 3.0: at least 4 for RGBA8 and depth).
TEST_F(MsaaAccuracy, TheDeviceOffersFourSamples) {
  GLint counts = 0;
  glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_NUM_SAMPLE_COUNTS, 1, &counts);
  std::vector<GLint> samples(static_cast<std::size_t>(std::max(counts, 0)));
  glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_SAMPLES, counts, samples.data());
  std::string list;
  for (GLint n : samples) list += " " + std::to_string(n);
  std::printf("RGBA8 sample counts:%s\n", list.c_str());
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  EXPECT_GE(maxSamples, 4);
}

}  // namespace
}  // namespace jcf::accuracy
