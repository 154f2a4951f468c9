// Outlines against their analytic position: the n.v outline (toon `outline_bias`) must cover
// exactly the pixels whose centres lie between each sphere's silhouette and its n.v = bias
// curve, the inverted hull (`hull_size`) those between the silhouette and the silhouette of
// the enlarged sphere; pixels that disagree must lie within a stated distance of a curve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "gpu_frame.h"
#include "jcf/gles/headless_context.h"
#include "jcf/reference/sphere_outline.h"
#include "with_context.h"

namespace jcf::accuracy {
namespace {

// Separated spheres: no hull reaches another sphere, so every outline pixel has one owner.
render::Scene separatedSpheres() {
  render::Scene s;
  const std::array<std::uint8_t, 4> red{230, 60, 50, 255}, blue{60, 90, 220, 255},
      white{250, 250, 250, 255}, grey{144, 144, 144, 255};
  s.atoms.push_back({-1.8f, 0.9f, 0.0f, 0.7f, red});
  s.atoms.push_back({1.6f, 1.0f, -0.6f, 0.8f, blue});
  s.atoms.push_back({-1.2f, -1.3f, 0.5f, 0.6f, white});
  s.atoms.push_back({1.4f, -1.2f, 0.3f, 0.65f, grey});
  s.radius = 2.8f;
  return s;
}

struct OutlineCase {
  const char* name;
  double outlineBias;  // n.v outline, or 0
  double hullSize;     // inverted hull, or 0
  bool orthographic;
};

struct OutlineMeasure {
  int outlinePixels = 0;
  int disagreeing = 0;             // GPU and analytic band disagree at the pixel centre
  double maxDisagreeDistance = 0;  // pixels from the disagreeing centre to the nearest curve
  double gpuMaxWidth = 0;          // how far outline pixel centres reach from the silhouette
  double analyticMaxWidth = 0;     // how far the analytic band reaches from it
};

class Outlines : public gles::test::WithGlesContext<::testing::TestWithParam<OutlineCase>> {};

TEST_P(Outlines, LieOnTheAnalyticBand) {
  const OutlineCase& c = GetParam();
  constexpr int kSize = 128;
  render::Scene scene = separatedSpheres();
  std::string shader = R"("shader": "toon", "properties": {"color": [255, 0, 255], "steps": 4,)"
                       R"( "outline_bias": )" +
                       std::to_string(c.outlineBias) + R"(, "hull_size": )" +
                       std::to_string(c.hullSize) + "}";
  std::string lights = R"([{"type": "directional", "position": [-1, 1, 2]}])";
  GpuFrame frame = renderJcf(oneShaderJcf(shader, lights, c.orthographic), scene, kSize, kSize);
  ASSERT_EQ(frame.error, "");
  auto camera = reference::PixelCamera::frame(frame.bundle.camera, scene, kSize, kSize);
  auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
  // Per sphere: its silhouette and the band's other edge.
  std::vector<reference::SphereCurve> silhouettes, edges;
  for (const auto& s : tracer.spheres()) {
    silhouettes.push_back(reference::silhouette(s, camera));
    if (c.hullSize > 0)
      edges.push_back(reference::silhouette({s.centre, s.radius * (1 + c.hullSize)}, camera));
    else
      edges.push_back(reference::SphereCurve(s, camera, c.outlineBias));
  }
  OutlineMeasure m;
  for (std::size_t i = 0; i < silhouettes.size(); ++i)
    for (const auto& p : edges[i].polygon())
      m.analyticMaxWidth =
          std::max(m.analyticMaxWidth, std::abs(silhouettes[i].signedDistance(p.x, p.y)));
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      double cx = x + 0.5, cy = y + 0.5;
      bool gpu = frame.pixel(x, y) == std::array<int, 3>{255, 0, 255};
      bool analytic = false;
      double nearestCurve = 1e9, fromSilhouette = 1e9;
      for (std::size_t i = 0; i < silhouettes.size(); ++i) {
        if (!edges[i].nearBox(cx, cy, 2) && !silhouettes[i].nearBox(cx, cy, 2)) continue;
        double s = silhouettes[i].signedDistance(cx, cy), e = edges[i].signedDistance(cx, cy);
        // n.v band: inside the silhouette, outside the n.v = b curve; hull: the reverse.
        analytic = analytic || (c.hullSize > 0 ? s > 0 && e < 0 : s < 0 && e > 0);
        nearestCurve = std::min({nearestCurve, std::abs(s), std::abs(e)});
        fromSilhouette = std::min(fromSilhouette, std::abs(s));
      }
      if (gpu) {
        ++m.outlinePixels;
        m.gpuMaxWidth = std::max(m.gpuMaxWidth, fromSilhouette);
      }
      if (gpu != analytic) {
        ++m.disagreeing;
        m.maxDisagreeDistance = std::max(m.maxDisagreeDistance, nearestCurve);
      }
    }
  std::printf(
      "%s: %d outline pixels, %d disagree (at most %.4f px from a curve), band reaches "
      "%.2f px from the silhouette on the GPU, %.2f px analytically\n",
      c.name, m.outlinePixels, m.disagreeing, m.maxDisagreeDistance, m.gpuMaxWidth,
      m.analyticMaxWidth);
  EXPECT_GT(m.outlinePixels, 100) << "the outline must be there to be measured";
  EXPECT_LE(m.maxDisagreeDistance, 0.05) << m.disagreeing << " pixels disagree";
  EXPECT_LE(m.disagreeing, m.outlinePixels / 50);
  EXPECT_LE(m.gpuMaxWidth, m.analyticMaxWidth + 0.05);
}

const OutlineCase kOutlineCases[] = {
    {"ViewDotNormalQuarter", 0.25, 0, false},  // the paper's range 0.25..0.5
    {"ViewDotNormalHalf", 0.5, 0, false},     {"ViewDotNormalHalfOrtho", 0.5, 0, true},
    {"HullEducation", 0, 0.45, false},  // configs/education.json
    {"HullEducationOrtho", 0, 0.45, true},    {"HullThin", 0, 0.1, false},
};

INSTANTIATE_TEST_SUITE_P(Configs, Outlines, ::testing::ValuesIn(kOutlineCases),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace jcf::accuracy
