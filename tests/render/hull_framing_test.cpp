// Framing and the depth range hold the whole inverted hull (issue 13): a toon style with
// hull_size 1.0 on C60 draws a red outline ring as wide as the atoms' radius; it must never be
// cut by the image border (the border rows and columns are background, in any aspect) and
// every atom's grown hull must lie inside the frustum, between the near and far planes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "compile_test_support.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/render/camera.h"
#include "jcf/render/renderer.h"
#include "jcf/scene/molecule_scene.h"
#include "png_writer.h"
#include "with_context.h"

namespace jcf::render {
namespace {

constexpr const char* kC60 =
    "/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml";
constexpr double kHullSize = 1.0;

// White background, red outline (nothing else in the picture is saturated red: C60 is grey).
std::string toonConfig(bool orthographic) {
  return std::string(R"({"camera": {"orthographic": )") + (orthographic ? "true" : "false") +
         R"(, "bgcolor": [255, 255, 255]},
  "mapping": {"atom": "t", "connector": "t", "post_effects": []},
  "shaders": [{"name": "t", "shader": "toon",
               "properties": {"color": [255, 0, 0], "hull_size": )" +
         std::to_string(kHullSize) + R"(, "steps": 4}}],
  "lights": [{"type": "directional", "position": [-1, 1, 2]}]})";
}

Scene c60() {
  molecule::ReadResult read = molecule::readMolecule(kC60);
  EXPECT_TRUE(read.molecule) << read.error << " (scripts/install-deps installs libavogadro-data)";
  return read.molecule ? scene::sceneOf(*read.molecule) : Scene{};
}

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  std::array<int, 3> at(int x, int y) const {
    const std::uint8_t* p = &rgba[static_cast<std::size_t>((y * width + x) * 4)];
    return {p[0], p[1], p[2]};
  }
  bool background(int x, int y) const {
    auto p = at(x, y);
    return p[0] > 245 && p[1] > 245 && p[2] > 245;
  }
};

class HullFraming : public gles::test::WithGlesContext<::testing::TestWithParam<bool>> {
 protected:
  Image render(const bundle::Bundle& b, const Scene& scene, int w, int h) {
    std::string error;
    auto renderer = Renderer::create(b, w, h, error);
    EXPECT_NE(renderer, nullptr) << error;
    if (!renderer) return {};
    EXPECT_EQ(renderer->render(scene), "");
    Image image{w, h, renderer->readOutput()};
    // Kept next to the test binary for a person to look at.
    render_cli::writePng(std::string(JCF_OUTPUT_DIR) + "/hull_framing_" +
                             (GetParam() ? "ortho" : "persp") + "_" + std::to_string(w) + "x" +
                             std::to_string(h) + ".png",
                         w, h, image.rgba);
    return image;
  }
};

TEST_P(HullFraming, NothingIsCutAtTheImageBorder) {
  const Scene scene = c60();
  const bundle::Bundle b = testing::compileText(toonConfig(GetParam())).bundle;
  ASSERT_EQ(b.camera.hullReach, static_cast<float>(std::sqrt(2.0) * kHullSize));
  for (auto [w, h] : {std::pair{240, 240}, std::pair{320, 200}, std::pair{200, 320}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const Image image = render(b, scene, w, h);
    ASSERT_EQ(image.rgba.size(), static_cast<std::size_t>(w * h * 4));
    // Nothing touches the border: the two outermost rows and columns are background.
    int touching = 0;
    for (int x = 0; x < w; ++x)
      for (int y : {0, 1, h - 2, h - 1}) touching += !image.background(x, y);
    for (int y = 0; y < h; ++y)
      for (int x : {0, 1, w - 2, w - 1}) touching += !image.background(x, y);
    EXPECT_EQ(touching, 0) << "pixels of the molecule on the image border";
  }
}

// The frustum holds every atom's grown hull: its sphere of radius (1 + hull_size) r lies
// between the near and far planes and inside the view on every side.
TEST_P(HullFraming, EveryGrownHullIsInsideTheFrustum) {
  const Scene scene = c60();
  ASSERT_FALSE(scene.atoms.empty());
  bundle::Bundle b = testing::compileText(toonConfig(GetParam())).bundle;
  for (float aspect : {1.0f, 1.6f, 0.625f}) {
    const FrameCamera camera = frameScene(b.camera, scene, aspect);
    int outside = 0;
    for (const AtomInstance& a : scene.atoms) {
      const float* m = camera.view.data();
      const float vx = m[0] * a.x + m[4] * a.y + m[8] * a.z + m[12];
      const float vy = m[1] * a.x + m[5] * a.y + m[9] * a.z + m[13];
      const float depth = -(m[2] * a.x + m[6] * a.y + m[10] * a.z + m[14]);
      const float r = a.radius * static_cast<float>(1 + kHullSize);
      if (depth - r < camera.nearPlane || depth + r > camera.farPlane) ++outside;
      // Distance of the centre to each side plane of the view, against the radius.
      for (auto [v, scale] :
           {std::pair{vx, camera.projScale[0]}, std::pair{vy, camera.projScale[1]}}) {
        const float toSide = GetParam() ? scale - std::abs(v)
                                        : (scale * depth - std::abs(v)) / std::hypot(1.0f, scale);
        if (toSide < r) ++outside;
      }
    }
    EXPECT_EQ(outside, 0) << "aspect " << aspect;
  }
}

// The narrowest fov a JCF accepts (0.01 degrees; a fov of 1e-30 drew only background) still
// frames the molecule, with 32-bit view-space depth fine enough: the picture covers what an
// orthographic camera's does, within 5 % of the pixels.
class NarrowestFov : public gles::test::WithGlesContext<::testing::Test> {};

TEST_F(NarrowestFov, FramesTheMoleculeLikeAnOrthographicCamera) {
  const Scene scene = c60();
  std::string perspective = toonConfig(false);
  perspective.replace(perspective.find(R"("orthographic": false)"), 21,
                      R"("orthographic": false, "fov": 0.01)");
  int covered[2] = {0, 0};
  for (int ortho = 0; ortho < 2; ++ortho) {
    const bundle::Bundle b = testing::compileText(ortho ? toonConfig(true) : perspective).bundle;
    std::string error;
    auto renderer = Renderer::create(b, 160, 160, error);
    ASSERT_NE(renderer, nullptr) << error;
    ASSERT_EQ(renderer->render(scene), "");
    const Image image{160, 160, renderer->readOutput()};
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 160; ++x) covered[ortho] += !image.background(x, y);
  }
  EXPECT_GT(covered[1], 160 * 160 / 4);
  EXPECT_NEAR(covered[0], covered[1], covered[1] / 20)
      << "fov 0.01 covers " << covered[0] << " pixels, orthographic " << covered[1];
}

INSTANTIATE_TEST_SUITE_P(Projections, HullFraming, ::testing::Values(false, true),
                         [](const auto& param) {
                           return std::string(param.param ? "Orthographic" : "Perspective");
                         });

}  // namespace
}  // namespace jcf::render
