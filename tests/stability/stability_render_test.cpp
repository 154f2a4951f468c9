// Extreme but valid JCF values, compiled in-process and rendered with the real Renderer on
// Mesa llvmpipe (64x64): every pass is probed for NaN/Inf (nan_probe.h), and where the picture
// has a simple expectation it is checked too. Values the validator rejects assert its error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "compile_test_support.h"
#include "jcf/bundle/srgb.h"
#include "jcf/gles/headless_context.h"
#include "jcf/number_text.h"
#include "jcf/render/renderer.h"
#include "nan_probe.h"
#include "with_context.h"

namespace jcf::stability {
namespace {

using render::Scene;
constexpr int kSize = 64;

// A ring of six atoms with bonds, `across` angstrom wide, centred on `centre`.
Scene ring(float across = 5.6f, std::array<float, 3> centre = {0, 0, 0}) {
  Scene s;
  float k = across / 5.6f;
  const std::array<std::uint8_t, 4> grey{144, 144, 144, 255}, red{255, 0, 0, 255};
  for (int i = 0; i < 6; ++i) {
    float a = static_cast<float>(i) * 3.14159265f / 3, b = a + 3.14159265f / 3;
    float x = 2.0f * k * std::cos(a), y = 2.0f * k * std::sin(a);
    s.atoms.push_back({centre[0] + x, centre[1] + y, centre[2], 0.8f * k, i % 2 ? red : grey});
    s.connectors.push_back({centre[0] + x, centre[1] + y, centre[2], 0.2f * k,
                            centre[0] + 2.0f * k * std::cos(b), centre[1] + 2.0f * k * std::sin(b),
                            centre[2], grey, red});
  }
  s.centerX = centre[0];
  s.centerY = centre[1];
  s.centerZ = centre[2];
  s.radius = 2.8f * k;
  return s;
}

std::string toon(const std::string& properties) {
  return R"("shader": "toon", "properties": {)" + properties + "}";
}
std::string post(const std::string& kind, const std::string& properties) {
  return R"(, {"name": "p", "shader": ")" + kind + R"(", "properties": {)" + properties + "}}";
}

class Stability : public gles::test::WithGlesContext<> {
 protected:
  // Renders `jcf` and (with `probe`) probes every pass; returns the output (empty on failure).
  // One compile per distinct JCF within a test: several render one config on many scenes, and
  // under the sanitizers each compile takes seconds.
  const pipeline::CompileOutput& compiled(const std::string& jcf) {
    static std::map<std::string, pipeline::CompileOutput> memo;
    auto it = memo.find(jcf);
    if (it == memo.end()) it = memo.emplace(jcf, testing::compileText(jcf)).first;
    return it->second;
  }

  std::vector<std::uint8_t> renderFinite(const std::string& jcf, const Scene& scene,
                                         bool probe = true) {
    const pipeline::CompileOutput& out = compiled(jcf);
    if (!out.ok()) return {};
    std::string error;
    auto renderer = render::Renderer::create(out.bundle, kSize, kSize, error);
    EXPECT_NE(renderer, nullptr) << error;
    if (!renderer) return {};
    EXPECT_EQ(renderer->render(scene), "");
    if (probe) {
      ProbeReport report = probeAllPasses(out.bundle, scene, kSize, kSize);
      EXPECT_EQ(report.error, "");
      EXPECT_EQ(report.nonFinite(), 0u) << "non-finite pixels: " << report.describe();
    }
    return renderer->readOutput();
  }
};

std::size_t differing(const std::vector<std::uint8_t>& rgba, std::array<std::uint8_t, 3> bg) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    n += rgba[i] != bg[0] || rgba[i + 1] != bg[1] || rgba[i + 2] != bg[2];
  return n;
}

// The probe itself must see a NaN: one injected into a depth write and one into a colour.
TEST_F(Stability, TheProbeFindsInjectedNaN) {
  auto out = testing::compileText(testing::singleShaderConfig(R"("shader": "basic")"));
  ASSERT_TRUE(out.ok());
  Scene scene = ring();
  for (const char* target : {"gl_FragDepth = ", "oColor = "}) {
    bundle::Bundle broken = out.bundle;
    for (auto& p : broken.programs) {
      std::size_t at = p.fragmentSource.find(target);
      ASSERT_NE(at, std::string::npos) << p.name;
      // sqrt of a negative number, not foldable: NaN on every covered pixel.
      p.fragmentSource.insert(
          at + std::string(target).size(),
          std::string("sqrt(-1.0 - gl_FragCoord.x) + ") + (target[0] == 'g' ? "" : "vec4(0.0) + "));
    }
    ProbeReport probe = probeAllPasses(broken, scene, kSize, kSize);
    ASSERT_EQ(probe.error, "");
    EXPECT_GT(probe.nonFinite(), 100u) << target;
  }
  ProbeReport clean = probeAllPasses(out.bundle, scene, kSize, kSize);
  EXPECT_EQ(clean.nonFinite(), 0u) << clean.describe();
}

// Toon output with a white albedo and a white light: only the band values sRGB(0.15 + B_k),
// B_k = k (scale+bias)^exponent / steps, capped at 128, plus the background.
void expectOnlyBands(const std::vector<std::uint8_t>& rgba, double scale, double bias,
                     double exponent, int steps) {
  std::set<int> allowed{0};
  double norm = std::pow(scale + bias, exponent);
  for (int k = 0; k <= 4 * steps; ++k) {
    double b = std::min(norm * k / steps, 128.0);
    allowed.insert(static_cast<int>(std::lround(255 * bundle::linearToSrgb(0.15 + b))));
  }
  std::size_t off = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    int v = rgba[i];
    bool near = allowed.count(v) || allowed.count(v - 1) || allowed.count(v + 1);
    off += !near || rgba[i + 1] != rgba[i] || rgba[i + 2] != rgba[i];
  }
  EXPECT_EQ(off, 0u) << "pixels off the toon bands";
}

// Atoms only, one directional light: the cheapest bundle that shows a surface shader.
std::string atomOnly(const std::string& shader) {
  return R"({"mapping": {"atom": "s"}, "shaders": [{"name": "s", )" + shader +
         R"(}], "lights": [{"type": "directional", "position": [1, 1, 1]}]})";
}

std::string whiteToon(double scale, double bias, double exponent, int steps) {
  return toon(R"("albedo": [255, 255, 255], "scale": )" + shortestNumber(scale) + R"(, "bias": )" +
              shortestNumber(bias) + R"(, "exponent": )" + shortestNumber(exponent) +
              R"(, "steps": )" + std::to_string(steps));
}

TEST_F(Stability, ToonExtremesRenderOnlyBandValues) {
  struct Case {
    double scale, bias, exponent;
    int steps;
  };
  const Case cases[] = {
      {1, 0.2, 1, 4},          // n.l below -b/a = -0.2: negative base, clamped to band 0
      {0.5, 0.5, 2, 4},        // n.l = -1 is exactly -b/a: base 0
      {0.5, 0.5, 1e-3, 4},     // exponent near 0
      {0.5, 0.5, 1.2e-38, 4},  // float's smallest normal: pow(0, 0) = NaN once
      {0.5, 0.5, 64, 64},      // large exponent, many steps
      {0.5, -0.4999, 1, 4},    // a + b near 0 (norm 1e-4)
      {1, 1, 1, 1},            // one step
      {0.5, 0.5, 1, 64},       // 64 steps
      {0.75, 0.25, 1, 4},      // band borders exactly at representable n.l (0, +-0.5...)
      {-0.5, 1, 2, 4},         // negative scale (a warning): brighter away from the light
      {100, 100, 2, 1},        // brightness above the cap
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(shortestNumber(c.scale) + " " + shortestNumber(c.bias) + " " +
                 shortestNumber(c.exponent) + " " + std::to_string(c.steps));
    auto rgba = renderFinite(atomOnly(whiteToon(c.scale, c.bias, c.exponent, c.steps)), ring());
    ASSERT_FALSE(rgba.empty());
    expectOnlyBands(rgba, c.scale, c.bias, c.exponent, c.steps);
    EXPECT_GT(differing(rgba, {0, 0, 0}), 300u) << "the molecule is drawn";
  }
}

std::string validationErrors(const std::string& jcf) {
  LoadResult loaded = loadConfigText(jcf, "t.json");
  EXPECT_FALSE(loaded.config.has_value());
  return formatText(loaded.diagnostics);
}

TEST_F(Stability, UnrepresentableToonValuesAreClearErrors) {
  std::string zero = validationErrors(testing::singleShaderConfig(whiteToon(0.5, -0.5, 1, 4)));
  EXPECT_NE(zero.find("scale + bias = 0 must be > 0"), std::string::npos) << zero;
  // (a+b)^g = 1e-128 baked as 0 and steps / 0 as inf: NaN on every pixel before this error.
  std::string tiny = validationErrors(testing::singleShaderConfig(whiteToon(0.5, -0.49, 64, 4)));
  EXPECT_NE(tiny.find("/exponent: (scale + bias)^exponent = 1.0000000000000568e-128 is outside"),
            std::string::npos)
      << tiny;
  std::string huge = validationErrors(testing::singleShaderConfig(whiteToon(100, 100, 64, 4)));
  EXPECT_NE(huge.find("is outside [1e-30, 1e30]"), std::string::npos) << huge;
  // Below float's normal range: refused where it is written, not baked as 0.
  std::string subnormal =
      validationErrors(testing::singleShaderConfig(whiteToon(0.5, 0.5, 1e-300, 4)));
  EXPECT_NE(subnormal.find("/exponent: expected a number in (0, 64], got 1e-300, which is below "
                           "32-bit floating point's smallest normal number"),
            std::string::npos)
      << subnormal;
}

// Several post effects of one kind chained in one bundle: each is planned and probed on its own.
std::string chain(const std::string& kind, const std::vector<std::string>& properties, bool ortho) {
  std::string shaders, names;
  for (std::size_t i = 0; i < properties.size(); ++i) {
    std::string n = "p" + std::to_string(i);
    shaders += R"(, {"name": ")" + n + R"(", "shader": ")" + kind + R"(", "properties": {)" +
               properties[i] + "}}";
    names += (i ? ", \"" : "\"") + n + "\"";
  }
  return testing::singleShaderConfig(
      R"("shader": "basic", "properties": {"color": [200, 200, 200]})", shaders, "[" + names + "]",
      ortho);
}

TEST_F(Stability, DofBordersThatCoincide) {
  // Zero-width layers everywhere, at 0 and at 1, and widths at float's smallest normal number
  // (below it a JCF is refused).
  for (bool ortho : {false, true}) {
    std::vector<std::string> layers =
        ortho ? std::vector<std::string>{"[0, 0.5, 0.5, 1]", "[0, 1.2e-38, 0.99999997, 1]",
                                         "[0.3, 0.3, 0.6, 0.6]", "[0, 0, 1, 1]"}
              : std::vector<std::string>{"[0, 0, 0, 0]", "[1, 1, 1, 1]", "[0.5, 0.5, 0.5, 0.5]",
                                         "[1.2e-38, 1.2e-38, 1, 1]"};
    for (auto& l : layers) l = R"("layers": )" + l;
    auto rgba = renderFinite(chain("dofPost", layers, ortho), ring());
    ASSERT_FALSE(rgba.empty());
    EXPECT_GT(differing(rgba, {0, 0, 0}), 300u) << "the molecule is drawn";
  }
}

TEST_F(Stability, SsaoRadiusFromTinyToLargerThanTheMolecule) {
  for (bool ortho : {false, true}) {
    std::vector<std::string> props =
        ortho ? std::vector<std::string>{R"("radius": 1e-3, "bias": 1e-4)",
                                         R"("radius": 100, "bias": 99)"}
              : std::vector<std::string>{R"("radius": 1e-6, "bias": 0)",
                                         R"("radius": 100, "samples": 8)"};
    auto rgba = renderFinite(chain("ssaoPost", props, ortho), ring());
    ASSERT_FALSE(rgba.empty());
    EXPECT_GT(differing(rgba, {0, 0, 0}), 300u) << "the molecule is drawn";
  }
}

// Every screen-space effect with both projections and the paper's four configs' effect mix.
TEST_F(Stability, EveryEffectInBothProjections) {
  for (bool ortho : {false, true}) {
    std::string jcf = testing::singleShaderConfig(
        toon(R"("outline_bias": 0.3, "hull_size": 0.1, "exponent": 2)"),
        post("ssaoPost", R"("resolution": "half")") +
            R"(, {"name": "d", "shader": "dofPost", "properties": {"layers": [0.1, 0.3, 0.6, 0.8]}})",
        R"(["d", "p"])", ortho);
    auto rgba = renderFinite(jcf, ring());
    ASSERT_FALSE(rgba.empty());
    EXPECT_GT(differing(rgba, {0, 0, 0}), 300u);
  }
}

// The bounding box of the non-background pixels.
std::array<int, 4> extent(const std::vector<std::uint8_t>& rgba, std::array<std::uint8_t, 3> bg) {
  std::array<int, 4> box{kSize, kSize, -1, -1};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      std::size_t i = static_cast<std::size_t>(y * kSize + x) * 4;
      if (rgba[i] == bg[0] && rgba[i + 1] == bg[1] && rgba[i + 2] == bg[2]) continue;
      box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y)};
    }
  return box;
}

// The same molecule at 1e-3 and 1e4 angstrom, far from the origin too: framed the same.
TEST_F(Stability, MoleculeSizeDoesNotChangeThePicture) {
  for (bool ortho : {false, true}) {
    std::string jcf = testing::singleShaderConfig(
        R"("shader": "basic")",
        post("ssaoPost", R"("radius": 1e-4, "bias": 1e-6)") +
            R"(, {"name": "d", "shader": "dofPost", "properties": {"layers": [0.1, 0.3, 0.6, 0.8]}})",
        R"(["d", "p"])", ortho);
    auto reference = extent(renderFinite(jcf, ring(), false), {0, 0, 0});
    for (float across : {1e-3f, 1e4f}) {
      for (std::array<float, 3> centre :
           {std::array<float, 3>{0, 0, 0}, {3 * across, 0, -across}}) {
        SCOPED_TRACE(std::to_string(across) + (ortho ? " ortho" : " persp"));
        // Off-centre copies only check the framing; the centred ones are probed too.
        auto rgba = renderFinite(jcf, ring(across, centre), centre[0] == 0);
        ASSERT_FALSE(rgba.empty());
        auto box = extent(rgba, {0, 0, 0});
        for (int i = 0; i < 4; ++i)
          EXPECT_NEAR(box[static_cast<std::size_t>(i)], reference[static_cast<std::size_t>(i)], 1)
              << "extent side " << i;
      }
    }
  }
}

// A wide field of view and margin 1 put the near plane at its floor, 1e-3 of the distance; a
// 5e4 A molecule puts the far plane at 1e5. (At fov 179 the ring itself shrinks below a pixel:
// the bounding sphere then spans the view only through perspective, not a precision issue.)
TEST_F(Stability, NearPlaneNearZeroFarPlaneAt1e5) {
  std::string jcf = R"({"camera": {"fov": 150, "margin": 1},
    "mapping": {"atom": "s", "connector": "s", "post_effects": ["p", "d"]},
    "shaders": [{"name": "s", "shader": "basic"},
                {"name": "p", "shader": "ssaoPost", "properties": {"radius": 100}},
                {"name": "d", "shader": "dofPost", "properties": {"layers": [0.1, 0.3, 0.6, 0.8]}}],
    "lights": [{"type": "directional", "position": [1, 1, 1]}]})";
  auto rgba = renderFinite(jcf, ring(5e4f));
  ASSERT_FALSE(rgba.empty());
  EXPECT_GT(differing(rgba, {0, 0, 0}), 300u);
}

TEST_F(Stability, CoincidentAtoms) {
  Scene s;
  const std::array<std::uint8_t, 4> c{144, 144, 144, 255};
  for (int i = 0; i < 4; ++i) s.atoms.push_back({0, 0, 0, 1, c});
  s.connectors.push_back({0, 0, 0, 0.2f, 0, 0, 0, c, c});  // zero-length bond
  s.radius = 1;
  for (bool ortho : {false, true}) {
    std::string jcf = testing::singleShaderConfig(
        toon(R"("outline_bias": 0.3, "hull_size": 0.1)"),
        post("ssaoPost", "") +
            R"(, {"name": "d", "shader": "dofPost", "properties": {"layers": [0.1, 0.3, 0.6, 0.8]}})",
        R"(["d", "p"])", ortho);
    auto rgba = renderFinite(jcf, s);
    ASSERT_FALSE(rgba.empty());
    EXPECT_GT(differing(rgba, {0, 0, 0}), 300u);
  }
}

}  // namespace
}  // namespace jcf::stability
