// Runs the committed bundles of the four paper styles (generated/) through the pass executor on
// Mesa llvmpipe with a small ring molecule, and checks what a viewer would: the molecule is in
// the middle, the background is the JCF's colour, nothing fails.
#include <gtest/gtest.h>

#include <cmath>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/srgb.h"
#include "jcf/gles/headless_context.h"
#include "jcf/render/renderer.h"
#include "png_writer.h"
#include "with_context.h"

namespace jcf::render {
namespace {

// A benzene-like ring: 6 carbons (grey) and 6 hydrogens (white) with bonds.
Scene ring() {
  Scene s;
  const std::array<std::uint8_t, 4> carbon{144, 144, 144, 255}, hydrogen{255, 255, 255, 255};
  for (int i = 0; i < 6; ++i) {
    float a = static_cast<float>(i) * 3.14159265f / 3;
    float cx = 1.4f * std::cos(a), cy = 1.4f * std::sin(a);
    float hx = 2.48f * std::cos(a), hy = 2.48f * std::sin(a);
    s.atoms.push_back({cx, cy, 0, 0.42f, carbon});
    s.atoms.push_back({hx, hy, 0, 0.3f, hydrogen});
    float b = static_cast<float>(i + 1) * 3.14159265f / 3;
    s.connectors.push_back(
        {cx, cy, 0, 0.15f, 1.4f * std::cos(b), 1.4f * std::sin(b), 0, carbon, carbon});
    s.connectors.push_back({cx, cy, 0, 0.15f, hx, hy, 0, carbon, hydrogen});
  }
  s.radius = 2.48f + 0.3f;
  return s;
}

class PaperStyles : public gles::test::WithGlesContext<::testing::TestWithParam<const char*>> {};

// A huge output is refused before anything is allocated, saying how much it would need.
class RendererLimits : public gles::test::WithGlesContext<> {};

TEST_F(RendererLimits, TargetsBeyondTheMemoryBudgetAreRefusedFirst) {
  bundle::ReadResult read =
      bundle::readBundleFile(std::string(JCF_SOURCE_DIR) + "/generated/advertisement.bundle");
  ASSERT_TRUE(read.bundle) << read.error;
  std::string error;
  EXPECT_EQ(Renderer::create(*read.bundle, 16384, 16384, error), nullptr);
  EXPECT_NE(error.find("MiB at 16384x16384, more than the renderer's 2048 MiB"), std::string::npos)
      << error;
}

TEST_P(PaperStyles, RenderTheMoleculeOverTheBackground) {
  std::string path = std::string(JCF_SOURCE_DIR) + "/generated/" + GetParam() + ".bundle";
  bundle::ReadResult read = bundle::readBundleFile(path);
  ASSERT_TRUE(read.bundle) << read.error;
  std::string error;
  constexpr int kW = 160, kH = 120;
  auto renderer = Renderer::create(*read.bundle, kW, kH, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_EQ(renderer->render(ring(), true), "");
  EXPECT_EQ(renderer->timings().size(), read.bundle->passes.size());
  auto rgba = renderer->readOutput();
  ASSERT_EQ(rgba.size(), static_cast<std::size_t>(kW * kH * 4));
  EXPECT_EQ(
      render_cli::writePng(std::string(JCF_OUTPUT_DIR) + "/" + GetParam() + ".png", kW, kH, rgba),
      "");
  auto pixel = [&](int x, int y) {
    const std::uint8_t* p = &rgba[static_cast<std::size_t>((y * kW + x) * 4)];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  // The corner shows the JCF background (display-encoded the same way the shaders encode).
  const auto& bg = read.bundle->camera.background;
  auto corner = pixel(2, 2);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(corner[static_cast<std::size_t>(c)],
                255.0 * bundle::linearToSrgb(bg[static_cast<std::size_t>(c)]), 0.6)
        << "corner channel " << c;
  // Carbon atoms sit 1.4 A from the centre: a ring of non-background pixels around it.
  int differing = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (pixel(x, y) != corner) ++differing;
  EXPECT_GT(differing, kW * kH / 10) << "the molecule covers a good part of the image";
  EXPECT_LT(differing, kW * kH * 9 / 10) << "and leaves background around it";
}

INSTANTIATE_TEST_SUITE_P(Bundles, PaperStyles,
                         ::testing::Values("advertisement", "education", "scientific", "future"));

TEST(RendererErrors, RejectsABadSizeAndABadProgram) {
  std::string error;
  auto context = gles::HeadlessContext::create(error);
  ASSERT_TRUE(context) << error;
  bundle::Bundle b;
  EXPECT_EQ(Renderer::create(b, 0, 10, error), nullptr);
  EXPECT_NE(error.find("outside"), std::string::npos);
  bundle::Program broken;
  broken.name = "broken";
  broken.vertexSource = "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n";
  broken.fragmentSource = "#version 300 es\nvoid main() { undefined_thing; }\n";
  b.programs.push_back(broken);
  EXPECT_EQ(Renderer::create(b, 8, 8, error), nullptr);
  EXPECT_NE(error.find("broken"), std::string::npos) << error;
  EXPECT_NE(error.find("fragment"), std::string::npos) << error;
}

TEST(Reload, ABadBundleLeavesTheOldOneWorking) {
  std::string error;
  auto context = gles::HeadlessContext::create(error);
  ASSERT_TRUE(context) << error;
  auto load = [](const char* name) {
    auto r = bundle::readBundleFile(std::string(JCF_SOURCE_DIR) + "/generated/" + name + ".bundle");
    EXPECT_TRUE(r.bundle) << r.error;
    return *r.bundle;
  };
  bundle::Bundle education = load("education");
  auto renderer = Renderer::create(education, 64, 48, error);
  ASSERT_NE(renderer, nullptr) << error;
  ASSERT_EQ(renderer->render(ring()), "");
  auto before = renderer->readOutput();

  bundle::Bundle broken = education;
  broken.programs[0].fragmentSource += "\nthis is not GLSL\n";
  std::string reload = reloadBundle(renderer, broken);
  EXPECT_NE(reload.find("previous one stays"), std::string::npos) << reload;
  ASSERT_EQ(renderer->render(ring()), "");
  EXPECT_EQ(renderer->readOutput(), before) << "the old bundle still draws the same frame";

  EXPECT_EQ(reloadBundle(renderer, load("scientific")), "");
  ASSERT_EQ(renderer->render(ring()), "");
  EXPECT_NE(renderer->readOutput(), before) << "the new style is in use";
  EXPECT_EQ(renderer->width(), 64);
}

}  // namespace
}  // namespace jcf::render
