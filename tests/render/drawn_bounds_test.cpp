// Post passes that cover only the drawn bounds (bundle::DrawObject::DrawnBounds,
// shader_src/post/bounds.vert) give the picture of the same passes drawn full screen: the
// octagon holds everything that differs from what the passes clear their targets to (the
// surfaces, the DoF blur's spread, the SSAO), in any aspect, through lens jitter, for every
// chain. A bound too tight shows as a cut ring of blur or occlusion along the octagon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include "compile_test_support.h"
#include "jcf/fileio/read_file.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/render/renderer.h"
#include "jcf/scene/molecule_scene.h"
#include "under_asan.h"
#include "with_context.h"

namespace jcf::render {
namespace {

#ifdef JCF_UNDER_ASAN
constexpr bool kUnderSanitizers = true;
#else
constexpr bool kUnderSanitizers = false;
#endif

constexpr const char* kC60 =
    "/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml";

// fullscreen.vert as GLSL ES 3.00: the full-screen triangle the bounded passes replace.
constexpr const char* kFullscreenVertex = R"(#version 300 es
out highp vec2 vUv;
void main() {
  highp vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  vUv = p * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// The same bundle with every bounded pass drawn as a full-screen triangle that clears nothing.
bundle::Bundle fullScreen(bundle::Bundle b) {
  for (auto& pass : b.passes) {
    if (pass.object != bundle::DrawObject::DrawnBounds) continue;
    pass.object = bundle::DrawObject::FullscreenTriangle;
    for (auto& a : pass.colorTargets) a.clear = bundle::ColorClear::Keep;
    bundle::Program& p = b.programs[pass.program];
    p.vertexSource = kFullscreenVertex;
    std::erase_if(p.uniforms, [](const bundle::UniformSlot& u) {
      return u.name == "uDrawnSphere" || u.name == "uProj" || u.name == "uOutputTexel";
    });
  }
  return b;
}

Scene c60() {
  molecule::ReadResult read = molecule::readMolecule(kC60);
  EXPECT_TRUE(read.molecule) << read.error << " (scripts/install-deps installs libavogadro-data)";
  return read.molecule ? scene::sceneOf(*read.molecule) : Scene{};
}

std::string configFile(const std::string& style) {
  std::string text;
  const std::string error = fileio::readFileLimited(
      std::string(JCF_SOURCE_DIR) + "/configs/" + style + ".json", 1 << 20, text);
  EXPECT_EQ(error, "");
  return text;
}

// A toon hull (drawn past the atoms' own sphere) under a chain of post effects; "CHAIN ortho"
// with an orthographic camera.
std::string chainConfig(std::string chain) {
  const bool ortho = chain.ends_with(" ortho");
  if (ortho) chain.resize(chain.size() - 6);
  return std::string(R"({"camera": {"bgcolor": [40, 50, 60], "fov": 40, "orthographic": )") +
         (ortho ? "true" : "false") + R"(},
  "mapping": {"atom": "t", "connector": "t", "post_effects": )" +
         chain + R"(},
  "shaders": [{"name": "t", "shader": "toon", "properties": {"hull_size": 0.6, "steps": 4}},
              {"name": "ao", "shader": "ssaoPost", "properties": {"intensity": 2}},
              {"name": "near", "shader": "dofPost",
               "properties": {"layers": [[0.35, 0.5, 0.6, 0.8]], "near_blur": 6, "far_blur": 3}}],
  "lights": [{"type": "directional", "position": [-1, 1, 2]}]})";
}

struct Difference {
  int pixels = 0;   // any channel off
  int largest = 0;  // levels
};

Difference compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Difference d;
  for (std::size_t i = 0; i + 3 < a.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int{a[i + c]} - int{b[i + c]}));
    d.pixels += m > 0;
    d.largest = std::max(d.largest, m);
  }
  return d;
}

class DrawnBounds : public gles::test::WithGlesContext<::testing::TestWithParam<std::string>> {};

std::vector<std::uint8_t> renderOnce(const bundle::Bundle& b, const Scene& scene, int w, int h,
                                     float jitter) {
  std::string error;
  auto renderer = Renderer::create(b, w, h, error);
  EXPECT_NE(renderer, nullptr) << error;
  if (!renderer) return {};
  renderer->setLensJitter(jitter, -0.5f * jitter, 12.0f);
  EXPECT_EQ(renderer->render(scene), "");
  return renderer->readOutput();
}

TEST_P(DrawnBounds, GiveTheFullScreenPicture) {
  const std::string& name = GetParam();
  std::string text = name.front() == '[' ? chainConfig(name) : configFile(name);
  // A multisampled frame without post effects ends with the (bounded) present pass.
  if (name == "scientific")
    text.replace(text.find("\"camera\": {"), 11, "\"camera\": {\"msaa\": 4,");
  const bundle::Bundle bounded = testing::compileText(text).bundle;
  ASSERT_FALSE(bounded.passes.empty());
  int boundedPasses = 0;
  for (const auto& p : bounded.passes) boundedPasses += p.object == bundle::DrawObject::DrawnBounds;
  ASSERT_GT(boundedPasses, 0) << "every style here has post effects or a present pass";
  const bundle::Bundle full = fullScreen(bounded);
  const Scene scene = c60();
  // Under the sanitizers (Mesa single-threaded) only the jittered framing: the off-axis one.
  const std::vector<std::tuple<int, int, float>> framings =
      kUnderSanitizers ? std::vector<std::tuple<int, int, float>>{{160, 160, 0.8f}}
                       : std::vector<std::tuple<int, int, float>>{
                             {200, 140, 0.0f}, {120, 200, 0.0f}, {160, 160, 0.8f}};
  for (auto [w, h, jitter] : framings) {
    SCOPED_TRACE(name + " " + std::to_string(w) + "x" + std::to_string(h) + " jitter " +
                 std::to_string(jitter));
    const auto a = renderOnce(bounded, scene, w, h, jitter);
    const auto b = renderOnce(full, scene, w, h, jitter);
    ASSERT_EQ(a.size(), b.size());
    const Difference d = compare(a, b);
    // The two interpolate vUv over different triangles: a rounding apart, which moves a
    // filtered value across an 8-bit step at a rare pixel (measured: at most 28 of 25,600, two
    // DoFs in a row).
    EXPECT_LE(d.largest, 1) << d.pixels << " pixels differ";
    EXPECT_LE(d.pixels, w * h / 500) << "up to " << d.largest << " levels";
  }
}

INSTANTIATE_TEST_SUITE_P(Styles, DrawnBounds,
                         ::testing::Values("advertisement", "future", "scientific", R"(["ao"])",
                                           R"(["near", "ao"])", R"(["ao", "near"])",
                                           R"(["near", "near"])", R"(["near", "ao"] ortho)"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n;
                           for (char c : i.param)
                             if (std::isalnum(static_cast<unsigned char>(c))) n += c;
                           return n;
                         });

}  // namespace
}  // namespace jcf::render
