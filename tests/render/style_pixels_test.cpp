// What each paper style must show, read back from real frames of the committed bundles (and of
// in-process variants of the same JCF with one effect removed, to isolate that effect): the
// outline colour along silhouettes where the style has an outline and none where it has not,
// darker SSAO creases than open surfaces, blurred edges outside the DoF focus range.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compile_test_support.h"
#include "jcf/bundle/codec.h"
#include "jcf/gles/headless_context.h"
#include "jcf/render/readback.h"
#include "jcf/render/renderer.h"
#include "png_writer.h"
#include "with_context.h"

namespace jcf::render {
namespace {

constexpr std::array<std::uint8_t, 4> kGrey{160, 160, 160, 255};

struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  FrameCamera camera;

  std::array<int, 3> at(int x, int y) const {
    const std::uint8_t* p = &rgba[static_cast<std::size_t>((y * width + x) * 4)];
    return {p[0], p[1], p[2]};
  }
  double luminance(int x, int y) const {
    auto p = at(x, y);
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
  }
  // Pixel (x right, y down) of a world point, through the renderer's own camera.
  std::array<double, 2> project(float x, float y, float z) const {
    const Mat4 m = multiply(camera.projection, camera.view);
    const float p[4] = {x, y, z, 1};
    float clip[4] = {0, 0, 0, 0};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) clip[r] += m[static_cast<std::size_t>(c * 4 + r)] * p[c];
    return {(clip[0] / clip[3] * 0.5 + 0.5) * width, (0.5 - clip[1] / clip[3] * 0.5) * height};
  }
};

class StylePixels : public gles::test::WithGlesContext<> {
 protected:
  static bundle::Bundle committed(const std::string& style) {
    auto r =
        bundle::readBundleFile(std::string(JCF_SOURCE_DIR) + "/generated/" + style + ".bundle");
    EXPECT_TRUE(r.bundle) << r.error;
    return r.bundle ? *r.bundle : bundle::Bundle{};
  }
  // The paper config `style` with its post effects replaced, compiled in-process.
  static bundle::Bundle withPostEffects(const std::string& style,
                                        const std::vector<std::string>& effects) {
    std::ifstream in(testing::configPath(style));
    nlohmann::json config = nlohmann::json::parse(in);
    config["mapping"]["post_effects"] = effects;
    return testing::compileText(config.dump(2), style + ".json").bundle;
  }

  Frame render(const bundle::Bundle& b, const Scene& scene, int w, int h) {
    std::string error;
    auto renderer = Renderer::create(b, w, h, error);
    EXPECT_NE(renderer, nullptr) << error;
    if (!renderer) return {};
    EXPECT_EQ(renderer->render(scene), "");
    Frame f{w, h, renderer->readOutput(),
            frameScene(b.camera, scene, static_cast<float>(w) / static_cast<float>(h))};
    // Kept next to the test binary for a person to look at when a check fails.
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    render_cli::writePng(
        std::string(JCF_OUTPUT_DIR) + "/" + name + "-" + std::to_string(++frames_) + ".png", w, h,
        f.rgba);
    return f;
  }

  int frames_ = 0;
};

Scene oneSphere(float radius) {
  Scene s;
  s.atoms.push_back({0, 0, 0, radius, kGrey});
  s.radius = radius;
  return s;
}

bool isBackground(const std::array<int, 3>& p, const std::array<int, 3>& bg) {
  return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) < 12;
}
bool isOutline(const std::array<int, 3>& p) { return std::max({p[0], p[1], p[2]}) <= 24; }

// Walks from the image border towards the sphere's centre along `rays` directions and returns,
// per ray, how many consecutive outline-coloured pixels follow the first non-background one.
std::vector<int> outlineRunsFromOutside(const Frame& f, int rays) {
  const auto bg = f.at(1, 1);
  const auto c = f.project(0, 0, 0);
  std::vector<int> runs;
  for (int i = 0; i < rays; ++i) {
    const double a = 2 * M_PI * (i + 0.5) / rays;
    const double reach = std::min(f.width, f.height) * 0.5 - 1;
    int run = -1, blended = 0;
    for (double t = reach; t > 0; t -= 0.5) {
      const int x = static_cast<int>(c[0] + t * std::cos(a)),
                y = static_cast<int>(c[1] + t * std::sin(a));
      const auto p = f.at(x, y);
      if (run < 0) {
        if (isBackground(p, bg)) continue;
        // An anti-aliased (MSAA) edge blends background and outline over about a pixel.
        if (!isOutline(p) && ++blended <= 3) continue;
        run = 0;
      }
      if (!isOutline(p)) break;
      ++run;
    }
    runs.push_back(run < 0 ? 0 : run / 2);  // half-pixel steps -> pixels
  }
  return runs;
}

TEST_F(StylePixels, EducationDrawsItsBlackHullOutlineAlongEverySilhouette) {
  const bundle::Bundle education = committed("education");
  constexpr int kW = 160, kH = 120;
  // The camera frames the bounding sphere, not the hull around it: frame 2 radii so the whole
  // ring is in the picture.
  Scene s = oneSphere(1.0f);
  s.radius = 2.0f;
  const Frame f = render(education, s, kW, kH);
  // The sphere's own silhouette: its projected radius in pixels (framed so the outline fits).
  const auto centre = f.project(0, 0, 0), rim = f.project(1.0f, 0, 0);
  const double sphere = std::abs(rim[0] - centre[0]);
  ASSERT_GT(sphere, 15) << "the sphere fills a good part of the frame";
  // hull_size 0.45: the hull is the sphere grown by 0.45 radii; its visible rim is that ring.
  const double expected = 0.45 * sphere;
  for (int run : outlineRunsFromOutside(f, 32)) {
    EXPECT_GE(run, expected * 0.6) << "outline ring too thin (expected about " << expected << ")";
    EXPECT_LE(run, expected * 1.4 + 1)
        << "outline ring too thick (expected about " << expected << ")";
  }
  EXPECT_FALSE(isOutline(f.at(static_cast<int>(centre[0]), static_cast<int>(centre[1]))))
      << "the inside is shaded, not outline";
}

TEST_F(StylePixels, FutureHasNoOutline) {
  // Future's toon has hull_size 0 and outline_bias 0: its silhouettes go straight from the
  // background to shaded colour.
  const Frame f = render(committed("future"), oneSphere(1.0f), 160, 120);
  for (int run : outlineRunsFromOutside(f, 32)) EXPECT_LE(run, 1);
}

TEST_F(StylePixels, AdvertisementSsaoDarkensTheCreaseNotTheOpenSurface) {
  // Two touching spheres: the crease between them is occluded, the caps facing the camera are
  // open. SSAO alone is isolated by rendering the same JCF with and without it.
  Scene s;
  s.atoms.push_back({-0.9f, 0, 0, 1.0f, kGrey});
  s.atoms.push_back({0.9f, 0, 0, 1.0f, kGrey});
  s.radius = 1.9f;
  constexpr int kW = 160, kH = 120;
  const Frame with = render(withPostEffects("advertisement", {"ssao"}), s, kW, kH);
  const Frame without = render(withPostEffects("advertisement", {}), s, kW, kH);
  auto ratio = [&](float x, float y, float z) {
    const auto p = with.project(x, y, z);
    const int px = static_cast<int>(p[0]), py = static_cast<int>(p[1]);
    return with.luminance(px, py) / std::max(1.0, without.luminance(px, py));
  };
  // The crease: where the two spheres meet, just in front of the contact circle.
  const double crease = ratio(0, 0, std::sqrt(1.0f - 0.81f) + 0.05f);
  // Open: the front cap of each sphere.
  const double open = 0.5 * (ratio(-0.9f, 0, 1.0f) + ratio(0.9f, 0, 1.0f));
  std::printf("SSAO luminance ratio (with / without): crease %.3f, open %.3f\n", crease, open);
  EXPECT_GT(open, 0.9) << "open surfaces keep nearly all their light";
  EXPECT_LT(crease, open - 0.1) << "the crease is darker with SSAO";
}

TEST_F(StylePixels, TheSsaoNormalTargetMarksTheBackgroundWithAlphaZero) {
  // ssao.frag skips background pixels by depth or by the normal's alpha 0
  // (shader_src/post/README.md): the surface pass's clear must leave alpha 0 there.
  std::string error;
  auto renderer = Renderer::create(committed("advertisement"), 64, 48, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_EQ(renderer->render(oneSphere(1.0f)), "");
  const TargetImage normal = render::readTargetNamed(*renderer, "scene.normal");
  ASSERT_EQ(normal.width, 64);
  EXPECT_EQ(normal.rgba[3], 0) << "corner: background";
  EXPECT_EQ(normal.rgba[static_cast<std::size_t>((24 * 64 + 32) * 4 + 3)], 255)
      << "centre: the sphere";
  const TargetImage color = render::readTargetNamed(*renderer, "scene.color");
  EXPECT_EQ(color.rgba[3], 255) << "the colour target keeps the opaque background";
}

// Pixels along a row whose luminance is between 10% and 90% of the way from the background to
// the object: the width of the edge, in pixels.
int edgeWidth(const Frame& f, int y, int xOutside, int xInside) {
  const double bg = f.luminance(xOutside, y), inside = f.luminance(xInside, y);
  int width = 0;
  for (int x = std::min(xOutside, xInside); x <= std::max(xOutside, xInside); ++x) {
    const double t = (f.luminance(x, y) - bg) / (inside - bg);
    if (t > 0.1 && t < 0.9) ++width;
  }
  return width;
}

TEST_F(StylePixels, FutureDofBlursEdgesBehindTheFocusRangeOnly) {
  // The bounding sphere (radius 10) sets the normalized depth: a small sphere at its back lies
  // past TR3 = 0.9 (the far layer), a big one at its front in the focus range [0, 0.7].
  Scene s;
  s.atoms.push_back({-3.0f, 0, 6.0f, 2.5f, kGrey});  // front surface at depth ~0.08
  s.atoms.push_back({4.0f, 0, -8.8f, 1.2f, kGrey});  // front surface at depth ~0.94
  s.radius = 10.0f;
  constexpr int kW = 256, kH = 192;
  const Frame blurred = render(committed("future"), s, kW, kH);
  const Frame sharp = render(withPostEffects("future", {}), s, kW, kH);
  const double depthRange = blurred.camera.farPlane - blurred.camera.nearPlane;
  ASSERT_GT(depthRange, 0);

  // Each sphere's edge on its side away from the other: blurred in linear light, the bright far
  // sphere's halo reaches further into the dark background between them than a display-space
  // blur's did.
  auto edges = [&](const Frame& f, float cx, float cz, float r) {
    const auto c = f.project(cx, 0, cz), rim = f.project(cx + r, 0, cz);
    const int y = static_cast<int>(c[1]);
    const int inside = static_cast<int>(c[0]);
    const float away = rim[0] > c[0] ? 6.0f : -6.0f;
    const int outside = static_cast<int>(rim[0] + (rim[0] - c[0]) * 0.8f + away);
    return edgeWidth(f, y, std::clamp(outside, 0, f.width - 1), inside);
  };
  const int farSharp = edges(sharp, 4.0f, -8.8f, 1.2f),
            farBlurred = edges(blurred, 4.0f, -8.8f, 1.2f);
  const int nearSharp = edges(sharp, -3.0f, 6.0f, -2.5f),
            nearBlurred = edges(blurred, -3.0f, 6.0f, -2.5f);
  std::printf("edge widths (px): far sphere %d sharp, %d with DoF; focus sphere %d, %d\n", farSharp,
              farBlurred, nearSharp, nearBlurred);
  EXPECT_LE(farSharp, 2) << "without DoF the far edge is crisp";
  EXPECT_GE(farBlurred, farSharp + 3) << "the far layer is blurred";
  // The far layer is blurred at half resolution and upsampled bilinearly, so the background
  // right next to an in-focus edge mixes in up to one half-resolution texel (2 output pixels).
  EXPECT_LE(nearBlurred, nearSharp + 2) << "the focus range stays sharp";
}

}  // namespace
}  // namespace jcf::render
