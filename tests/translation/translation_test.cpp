// Specialization preserves meaning: for the paper's configs and a seeded sample of random valid
// JCFs (tests/property), the specialized bundle and the same plan run on the unspecialized
// uber-shaders (every constant a uniform) render the same picture on llvmpipe, within 1/255
// per channel except a stated share of channels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "jcf/bundle/executable.h"
#include "jcf/render/renderer.h"
#include "jcf/validate.h"
#include "translation_sample.h"
#include "unspecialized_bundle.h"
#include "with_context.h"

namespace jcf::translation {
namespace {

constexpr int kWidth = 64, kHeight = 48;
// Folding at compile time and evaluating the same expression per pixel may round differently
// in the last bit; where that lands on a band edge (toon steps, the outline threshold, a
// shadow-map comparison), a pixel flips. Measured worst share over the sample: see
// docs/compiler.md ("Translation validation").
constexpr double kMaxShareOff = 0.01;

render::Scene ring() {
  render::Scene s;
  const std::array<std::uint8_t, 4> grey{144, 144, 144, 255}, red{255, 13, 13, 255};
  for (int i = 0; i < 6; ++i) {
    float a = static_cast<float>(i) * 3.14159265f / 3, b = a + 3.14159265f / 3;
    float x = 2.0f * std::cos(a), y = 2.0f * std::sin(a), z = i % 2 ? 0.6f : -0.6f;
    s.atoms.push_back({x, y, z, 0.8f, i % 2 ? red : grey});
    s.connectors.push_back(
        {x, y, z, 0.2f, 2.0f * std::cos(b), 2.0f * std::sin(b), i % 2 ? -0.6f : 0.6f, grey, red});
  }
  s.radius = 3.0f;
  return s;
}

struct Comparison {
  std::size_t channelsOff = 0, channels = 0;
  int maxDifference = 0;
  double share() const {
    return channels ? static_cast<double>(channelsOff) / static_cast<double>(channels) : 0;
  }
};

class Translation : public gles::test::WithGlesContext<> {
 protected:
  std::vector<std::uint8_t> render(const bundle::Bundle& b) {
    std::string error;
    auto renderer = render::Renderer::create(b, kWidth, kHeight, error);
    EXPECT_NE(renderer, nullptr) << error;
    if (!renderer) return {};
    std::string e = renderer->render(ring());
    EXPECT_EQ(e, "");
    return renderer->readOutput();
  }

  static Comparison differences(const std::vector<std::uint8_t>& a,
                                const std::vector<std::uint8_t>& b) {
    Comparison c;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
      if (i % 4 == 3) continue;  // alpha is 1 everywhere
      int d = std::abs(int{a[i]} - int{b[i]});
      c.maxDifference = std::max(c.maxDifference, d);
      c.channelsOff += d > 1;
      ++c.channels;
    }
    return c;
  }

  Comparison compare(const std::string& jcf, const std::string& label) {
    LoadResult loaded = loadConfigText(jcf, label);
    EXPECT_TRUE(loaded.config) << label << "\n" << formatText(loaded.diagnostics);
    if (!loaded.config) return {};
    pipeline::CompileOutput compiled = pipeline::compileConfig(*loaded.config, jcf, label);
    EXPECT_TRUE(compiled.ok()) << label << "\n" << spirv::formatDiagnostics(compiled.diagnostics);
    if (!compiled.ok()) return {};
    UnspecializedResult reference = unspecializedBundle(compiled);
    EXPECT_EQ(reference.error, "") << label;
    EXPECT_EQ(bundle::checkExecutable(reference.bundle), "") << label;
    auto specialized = render(compiled.bundle);
    auto unspecialized = render(reference.bundle);
    if (specialized.size() != unspecialized.size() || specialized.empty()) {
      ADD_FAILURE() << label << ": no picture to compare";
      return {};
    }
    Comparison c = differences(specialized, unspecialized);
    EXPECT_LE(c.share(), kMaxShareOff)
        << label << ": " << c.channelsOff << " of " << c.channels
        << " channels off by more than 1/255 (max " << c.maxDifference << ")\n"
        << jcf;
    return c;
  }
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(Translation, PaperConfigsRenderTheSameUnspecialized) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    Comparison c = compare(readFile(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json"),
                           std::string(name) + ".json");
    std::cout << name << ": " << c.channelsOff << "/" << c.channels << " channels off, max "
              << c.maxDifference << "\n";
  }
}

// The comparison can fail: the reference fed one wrong constant (a light's red, 0.8 of what the
// JCF says) is caught.
TEST_F(Translation, AWrongConstantIsCaught) {
  std::string jcf = readFile(std::string(JCF_SOURCE_DIR) + "/configs/scientific.json");
  LoadResult loaded = loadConfigText(jcf, "scientific.json");
  ASSERT_TRUE(loaded.config);
  pipeline::CompileOutput compiled = pipeline::compileConfig(*loaded.config, jcf, "s.json");
  UnspecializedResult reference = unspecializedBundle(compiled);
  ASSERT_EQ(reference.error, "");
  int changed = 0;
  for (auto& p : reference.bundle.programs)
    for (auto& v : p.values)
      if (v.name == "L0_R") {
        v.data[0] *= 0.8f;
        ++changed;
      }
  ASSERT_GT(changed, 0);
  Comparison c = differences(render(compiled.bundle), render(reference.bundle));
  EXPECT_GT(c.share(), kMaxShareOff) << c.channelsOff << " of " << c.channels;
}

TEST_F(Translation, RandomConfigsRenderTheSameUnspecialized) {
  Comparison worst;
  for (const auto& [label, jcf] : translationSample()) {
    Comparison c = compare(jcf, label);
    if (c.share() >= worst.share()) worst = c;
  }
  std::cout << "worst share off: " << worst.share() << " (max difference " << worst.maxDifference
            << ")\n";
}

}  // namespace
}  // namespace jcf::translation
