#include "shadow_sweep.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "config_variants.h"
#include "frame_timing.h"
#include "jcf/model.h"
#include "jcf/reference/small_scene.h"
#include "jcf/validate.h"
#include "quality_report.h"
#include "shadow_error.h"
#include "static_cost.h"

namespace jcf::quality {
namespace {

constexpr int kTestWidth = 192, kTestHeight = 160;  // as tests/accuracy/shadow_test.cpp
constexpr double kShadowTolerance = 8;              // 1/255 steps: "visibly off"

std::unique_ptr<render::Renderer> rendererOf(const bundle::Bundle& b, int w, int h) {
  std::string error;
  auto r = render::Renderer::create(b, w, h, error);
  if (!r) throw std::runtime_error(error);
  return r;
}

DisplayImage renderImage(const bundle::Bundle& b, const render::Scene& scene, int w, int h) {
  auto r = rendererOf(b, w, h);
  if (std::string e = r->render(scene); !e.empty()) throw std::runtime_error(e);
  return fromRgba(r->readOutput(), w, h);
}

Config configOf(const std::string& text) {
  LoadResult loaded = loadConfigText(text, "shadow.json");
  if (!loaded.config) throw std::runtime_error(formatText(loaded.diagnostics));
  return *loaded.config;
}

// The references of one shadow mode on both scenes, traced once: the map size and taps change
// the GPU's approximation, not the light it stands for.
struct References {
  DisplayImage molecule, testScene;
};

}  // namespace

render::Scene shadowTestScene() { return reference::smallScene(true); }

ShadowSweep shadowSweep(const ShadowSweepInput& in) {
  ShadowSweep out;
  const render::Scene testScene = shadowTestScene();
  std::vector<int> maps{256, 512, 1024, 2048};
  std::vector<int> taps{1, 2, 4, 6, 8, 12, 16};
  if (in.quick) {
    maps = {256, 1024, 2048};
    taps = {2, 6, 16};
  }
  // The shadow's own cost: the frame against plain Scientific's on the same profile.
  StaticCost plain =
      staticCost(compileJcf(in.scientific.dump(2), "scientific.json"), "", *in.profile);
  std::map<std::string, References> refs;
  for (const std::string mode : {"hard", "soft"}) {
    std::vector<int> tapList = mode == "hard" ? std::vector<int>{1} : taps;
    for (int mapSize : maps)
      for (int n : tapList) {
        QualityPoint p;
        p.effect = "shadow";
        p.shadow = mode;
        p.mapSize = mapSize;
        p.taps = n;
        p.resolution = std::to_string(mapSize);
        p.tolerance = kShadowTolerance;
        p.label = mode == "hard"
                      ? "hard, map " + std::to_string(mapSize)
                      : "soft " + std::to_string(n) + " taps, map " + std::to_string(mapSize);
        p.series =
            mode == "hard" ? "hard (labels: map size)" : "soft, map " + std::to_string(mapSize);
        p.tag = mode == "hard" ? std::to_string(mapSize) : std::to_string(n);
        std::string text = withShadow(in.scientific, mode, mapSize, n).dump(2);
        pipeline::CompileOutput c = compileJcf(text, "shadow.json");
        StaticCost cost = staticCost(c, "", *in.profile);
        p.effectCyclesPerPixel = cost.frameCyclesPerPixel - plain.frameCyclesPerPixel;
        p.frameCyclesPerPixel = cost.frameCyclesPerPixel;
        p.frameSamplesPerPixel = cost.frameSamplesPerPixel;
        p.programCycles = cost.programCycles;
        p.fitsBudget = cost.fits;
        p.overLimits = cost.overLimits;
        auto timed = rendererOf(c.bundle, in.timeSize, in.timeSize);
        TimingRatio t = interleavedRatio(*timed, *in.baseline, *in.molecule, in.frames);
        p.timeRatio = t.ratio;
        p.frameMs = t.medianMs;
        p.baselineMs = t.baselineMedianMs;
        if (!refs.count(mode)) {
          Config config = configOf(text);
          auto start = std::chrono::steady_clock::now();
          References r{
              shadowReference(config, c.bundle, *in.molecule, in.errorSize, in.errorSize, true),
              shadowReference(config, c.bundle, testScene, kTestWidth, kTestHeight, true)};
          double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          DisplayImage unshadowed =
              shadowReference(config, c.bundle, *in.molecule, in.errorSize, in.errorSize, false);
          DisplayImage unshadowedTest =
              shadowReference(config, c.bundle, testScene, kTestWidth, kTestHeight, false);
          char note[256];
          std::snprintf(note, sizeof note,
                        "%s: the shadow-ray reference took %.1f s; leaving the shadow out "
                        "scores RMSE %.3f (molecule) and %.3f (test scene)",
                        mode.c_str(), seconds,
                        displayError(unshadowed, r.molecule, kShadowTolerance).rmse,
                        displayError(unshadowedTest, r.testScene, kShadowTolerance).rmse);
          out.notes.push_back(note);
          std::printf("shadow %s\n", note);
          refs.emplace(mode, std::move(r));
        }
        const References& r = refs.at(mode);
        p.error = displayError(renderImage(c.bundle, *in.molecule, in.errorSize, in.errorSize),
                               r.molecule, kShadowTolerance);
        p.secondError = displayError(renderImage(c.bundle, testScene, kTestWidth, kTestHeight),
                                     r.testScene, kShadowTolerance);
        std::printf(
            "shadow %-26s time x%.3f  cycles/px %.2f  tex/px %.2f  RMSE %.3f / %.3f (test)%s\n",
            p.label.c_str(), p.timeRatio, p.effectCyclesPerPixel, p.frameSamplesPerPixel,
            p.error.rmse, p.secondError.rmse, p.fitsBudget ? "" : "  OVER");
        out.points.push_back(p);
      }
  }
  return out;
}

std::string shadowSection(const std::vector<QualityPoint>& points, const ShadowSweep& sweep,
                          int hardPick, int softPick, double noise, const std::string& plotError) {
  auto f = [](double v, int digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return std::string(b);
  };
  auto figures = [&](const QualityPoint& p) {
    return "RMSE " + f(p.error.rmse, 3) + " (test scene " + f(p.secondError.rmse, 3) + "), " +
           f(p.effectCyclesPerPixel, 2) + " cycles/px over Scientific, " +
           f(p.frameSamplesPerPixel, 1) + " texture samples/px in the frame, time x" +
           f(p.timeRatio, 2);
  };
  std::ostringstream md;
  md << "## Shadows\n\n![Shadows](quality_shadow.png)\n\n"
     << plotError << "\n\n"
     << "Scientific with its key light at [1, 1.5, 2] casting the shadow (strength 1); error = "
        "RMSE of every channel of every pixel in 1/255 steps against shadow rays "
        "(`reference/shadow_rays.h`; soft: a 16 x 16 grid over the 0.05 rad light disc the "
        "filter stands for), on the molecule (the plot, the front, the picks) and on the "
        "accuracy tests' small scene (`tests/accuracy/shadow_test.cpp`, 192 x 160). "
        "Shadow cycles/px = the frame's budget cycles over plain Scientific's (the map pass "
        "at its size plus the lookups in the surface passes). The front is per shadow type "
        "(each has its own reference); the time ratio is taken at 384 x 384, where a 2048 map "
        "has 28 times the frame's pixels (at the budget's 1920 x 1080, twice).\n\n";
  for (const auto& n : sweep.notes) md << "- " << n << "\n";
  md << "\n" << shadowTable(points) << "\n";
  for (auto [pick, mode] : {std::pair{hardPick, "hard"}, std::pair{softPick, "soft"}}) {
    if (pick < 0) {
      md << "**No " << mode << " point fits the mid-range budget.**\n\n";
      continue;
    }
    const auto& p = points[static_cast<std::size_t>(pick)];
    md << "**Pick for " << mode << ", mid-range: " << p.label << "**: of the " << mode
       << " points whose whole frame passes every mid-range limit, the statically cheapest "
          "within "
       << f(noise, 2) << " RMSE of the least error" << (p.onFront ? " (on the measured front)" : "")
       << "; " << figures(p) << ".\n\n";
    for (const auto& shipped : points)
      if (shipped.effect == "shadow" && shipped.shadow == mode &&
          shipped.mapSize == static_cast<int>(mode == std::string("hard")
                                                  ? kDefaultHardShadowMap
                                                  : kDefaultSoftShadowMap) &&
          (shipped.shadow == "hard" || shipped.taps == kDefaultShadowTaps))
        md << "**Shipped default for " << mode << ": " << shipped.label
           << "** (docs/jcf.md): " << figures(shipped) << ".\n\n";
  }
  return md.str();
}

}  // namespace jcf::quality
