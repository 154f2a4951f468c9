// MSAA: edge error against a 16x supersampled render, time on llvmpipe and the budget model's
// price, per style and sample count (docs/accuracy.md "Anti-aliasing"). Writes
// bench/results/msaa.{json,md}. Run by scripts/bench-msaa; figures, never assertions.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../quality/frame_timing.h"
#include "../quality/static_cost.h"
#include "jcf/budget/profile.h"
#include "jcf/gles/headless_context.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/reference/image_error.h"
#include "jcf/reference/supersampled.h"
#include "jcf/scene/molecule_scene.h"

namespace jcf::msaa_bench {
namespace {

using nlohmann::ordered_json;

constexpr const char* kMolecule = "/usr/share/pymol/test/dat/3al1.pdb";
constexpr int kErrorSize = 256, kTimeSize = 512, kFactor = 4, kEdgeThreshold = 8;

struct Options {
  std::string out = "bench/results";
  int frames = 9;
};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string withMsaa(std::string jcf, int samples) {
  const std::string camera = "\"camera\": {";
  jcf.insert(jcf.find(camera) + camera.size(), " \"msaa\": " + std::to_string(samples) + ",");
  return jcf;
}

// The point's picture: `samples` per pixel; `coverage` false draws the multisampled bundle
// with the single-sampled programs and no alpha to coverage: what MSAA alone does for
// impostors that discard per pixel.
struct Point {
  std::string style;
  int samples = 1;
  bool coverage = true;
  std::string label() const {
    return std::to_string(samples) + "x" + (coverage || samples == 1 ? "" : " without coverage");
  }
};

std::unique_ptr<render::Renderer> rendererFor(bundle::Bundle b, const Point& p, int size,
                                              const bundle::Bundle& single) {
  if (!p.coverage) {
    for (auto& pass : b.passes) pass.alphaToCoverage = false;
    for (auto& program : b.programs)
      for (const auto& plain : single.programs)
        if (plain.name == program.name) program = plain;
  }
  std::string error;
  auto r = render::Renderer::create(b, size, size, error);
  if (!r) throw std::runtime_error(p.style + " " + p.label() + ": " + error);
  return r;
}

// `text`: the style's JCF; `single`: it compiled single-sampled (the baseline, and the 1x point).
ordered_json measure(const Point& p, const std::string& text, const pipeline::CompileOutput& single,
                     const render::Scene& scene, const budget::Profile& profile,
                     const reference::SupersampledImage& ref, int frames) {
  const pipeline::CompileOutput multi =
      p.samples == 1 ? pipeline::CompileOutput{}
                     : quality::compileJcf(withMsaa(text, p.samples), p.style);
  const pipeline::CompileOutput& compiled = p.samples == 1 ? single : multi;
  auto renderer = rendererFor(compiled.bundle, p, kErrorSize, single.bundle);
  if (std::string e = renderer->render(scene); !e.empty()) throw std::runtime_error(e);
  reference::ColorImage image = reference::colorImageOf(renderer->readOutputImage());
  const reference::ErrorStats edges =
      reference::compareRgb(image.rgb, ref.image.rgb, ref.edges, 0.05);
  const reference::ErrorStats all = reference::compareRgb(image.rgb, ref.image.rgb, {}, 0.05);
  auto timed = rendererFor(compiled.bundle, p, kTimeSize, single.bundle);
  auto baseline = rendererFor(single.bundle, {p.style, 1, true}, kTimeSize, single.bundle);
  const quality::TimingRatio time = quality::interleavedRatio(*timed, *baseline, scene, frames);
  const quality::StaticCost cost = quality::staticCost(compiled, "msaa.", profile);
  const quality::StaticCost base = quality::staticCost(single, "msaa.", profile);
  return {{"style", p.style},
          {"samples", p.samples},
          {"coverage", p.coverage},
          {"edgePixels", edges.pixels},
          {"edgeRmse", edges.rmse},
          {"edgeMax", edges.maxError},
          {"imageRmse", all.rmse},
          {"timeRatio", time.ratio},
          {"frameCyclesPerPixel", cost.frameCyclesPerPixel},
          {"addedCyclesPerPixel", cost.frameCyclesPerPixel - base.frameCyclesPerPixel},
          {"fitsMidRange", cost.fits}};
}

std::string markdown(const ordered_json& results, const std::string& about) {
  std::ostringstream md;
  md << "# MSAA: edge error, time and cost (msaa_bench)\n\nWritten by `scripts/bench-msaa`; "
        "what is compared: [docs/accuracy.md](../../docs/accuracy.md) \"Anti-aliasing\". "
     << about << "\n\n"
     << "| style | samples | edge pixels | edge RMSE | edge max | image RMSE | time ratio | "
        "frame cycles/px | added by MSAA | fits mid-range |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const auto& r : results) {
    const std::string label = std::to_string(r["samples"].get<int>()) + "x" +
                              (r["coverage"].get<bool>() ? "" : ", no edge coverage");
    std::snprintf(
        line, sizeof line, "| %s | %s | %zu | %.4f | %.3f | %.4f | %.2f | %.1f | %.2f | %s |\n",
        r["style"].get<std::string>().c_str(), label.c_str(), r["edgePixels"].get<std::size_t>(),
        r["edgeRmse"].get<double>(), r["edgeMax"].get<double>(), r["imageRmse"].get<double>(),
        r["timeRatio"].get<double>(), r["frameCyclesPerPixel"].get<double>(),
        r["addedCyclesPerPixel"].get<double>(), r["fitsMidRange"].get<bool>() ? "yes" : "no");
    md << line;
  }
  return md.str();
}

int run(const Options& o) {
  std::string error;
  auto context = gles::HeadlessContext::create(error);
  if (!context) throw std::runtime_error("no GLES context: " + error);
  budget::ProfileResult profile =
      budget::loadProfile(std::string(JCF_SOURCE_DIR) + "/configs/budgets/mid-range.json");
  if (!profile.ok()) throw std::runtime_error(profile.error());
  molecule::ReadResult read = molecule::readMolecule(kMolecule);
  if (!read.molecule) throw std::runtime_error(std::string(kMolecule) + ": " + read.error);
  const render::Scene scene = scene::sceneOf(*read.molecule);
  ordered_json results = ordered_json::array();
  for (const char* style : {"scientific", "education", "future", "advertisement"}) {
    const std::string text = readText(std::string(JCF_SOURCE_DIR) + "/configs/" + style + ".json");
    const pipeline::CompileOutput single = quality::compileJcf(withMsaa(text, 1), style);
    const reference::SupersampledImage ref = reference::renderSupersampled(
        single.bundle, scene, kErrorSize, kErrorSize, kFactor, kEdgeThreshold, error);
    if (!error.empty()) throw std::runtime_error(error);
    for (const Point& p : {Point{style, 1, true}, Point{style, 2, true}, Point{style, 4, false},
                           Point{style, 4, true}}) {
      results.push_back(measure(p, text, single, scene, profile.profile(), ref, o.frames));
      std::cerr << style << " " << p.label() << ": edge RMSE " << results.back()["edgeRmse"]
                << ", time x" << results.back()["timeRatio"] << "\n";
    }
  }
  const std::string about =
      "Molecule " + std::string(kMolecule) + " (" + std::to_string(scene.atoms.size()) +
      " atoms) in each paper style; errors at " + std::to_string(kErrorSize) +
      "^2 against the same bundle single-sampled at " + std::to_string(kFactor) +
      "x the size with each block averaged (16 samples), edge pixels = blocks spanning more than " +
      std::to_string(kEdgeThreshold) + "/255; time ratio = median over " +
      std::to_string(o.frames) + " interleaved frame pairs against the same style at 1x, " +
      std::to_string(kTimeSize) +
      "^2, Mesa llvmpipe (4 samples only: 2x runs as 4x); cycles: "
      "the budget model, mid-range profile.";
  std::ofstream(o.out + "/msaa.json")
      << ordered_json{{"about", about}, {"results", results}}.dump(2) << "\n";
  std::ofstream(o.out + "/msaa.md") << markdown(results, about);
  return 0;
}

}  // namespace
}  // namespace jcf::msaa_bench

int main(int argc, char** argv) {
  jcf::msaa_bench::Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      o.out = argv[++i];
    } else if (a == "--frames" && i + 1 < argc) {
      o.frames = std::stoi(argv[++i]);
    } else {
      std::cerr << "usage: msaa_bench [--out DIR] [--frames N]\n";
      return 2;
    }
  }
  try {
    return jcf::msaa_bench::run(o);
  } catch (const std::exception& e) {
    std::cerr << "msaa_bench: " << e.what() << "\n";
    return 1;
  }
}
