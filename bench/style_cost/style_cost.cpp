// style_cost: the frame cost of the four paper styles (configs/*.json; and Advertisement with
// half-resolution SSAO, bench/style_cost/advertisement_ssao_half.json) on one molecule on
// llvmpipe, side by side, and what the budget model predicts for each on the mid-range phone
// profile. Not a test: it asserts nothing about time (docs/runtime.md "Frame cost of the
// styles"). Writes OUT/style_cost.json and OUT/style_cost.md.
//
//   build/bin/style_cost [--out DIR] [--size WxH] [--rounds N] [--molecule FILE]
//                        [--before EARLIER.json [--before-label TEXT]]
#include <GLES3/gl3.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "../quality/static_cost.h"
#include "jcf/fileio/atomic_write.h"
#include "jcf/fileio/read_file.h"
#include "jcf/gles/headless_context.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/scene/molecule_scene.h"
#include "style_report.h"

namespace jcf::style_cost {
namespace {

// The four paper styles single-sampled (like for like with the figures before MSAA),
// Advertisement with the cheaper SSAO path the JCF can ask for ("resolution": "half";
// docs/runtime.md "Frame cost of the styles"), and Advertisement and Scientific at the 4x MSAA
// the mid-range profile ships them with.
struct Style {
  const char* name;
  const char* path;  // under the source directory
};
constexpr Style kStyles[] = {
    {"advertisement", "configs/advertisement.json"},
    {"advertisement-ssao-half", "bench/style_cost/advertisement_ssao_half.json"},
    {"advertisement-msaa4", "bench/style_cost/advertisement_msaa4.json"},
    {"scientific-msaa4", "bench/style_cost/scientific_msaa4.json"},
    {"education", "configs/education.json"},
    {"future", "configs/future.json"},
    {"scientific", "configs/scientific.json"}};
constexpr const char* kBaseline = "scientific";

struct Options {
  std::string out = std::string(JCF_SOURCE_DIR) + "/bench/results";
  std::string molecule = "/usr/share/doc/python-biopython-doc/Tests/PDB/7DDO.pdb.gz";
  int width = 1920, height = 1080, rounds = 9;
  std::string before, beforeLabel = "an earlier run";
};

[[noreturn]] void usage(const std::string& why) {
  throw std::runtime_error(why +
                           "\nusage: style_cost [--out DIR] [--size WxH] [--rounds N] "
                           "[--molecule FILE] [--before EARLIER.json [--before-label TEXT]]");
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--out") {
      o.out = value();
    } else if (a == "--molecule") {
      o.molecule = value();
    } else if (a == "--before") {
      o.before = value();
    } else if (a == "--before-label") {
      o.beforeLabel = value();
    } else if (a == "--rounds") {
      o.rounds = std::atoi(value().c_str());
      if (o.rounds < 1) usage("--rounds must be at least 1");
    } else if (a == "--size") {
      std::string v = value();
      if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 1 || o.height < 1)
        usage("--size takes WxH, e.g. 1920x1080");
    } else {
      usage("unknown argument " + a);
    }
  }
  return o;
}

std::string readText(const std::string& path) {
  std::string text;
  if (std::string e = fileio::readFileLimited(path, 16u << 20, text); !e.empty())
    throw std::runtime_error(path + ": " + e);
  return text;
}

void write(const std::string& path, const std::string& text) {
  std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()),
                                      text.size());
  if (std::string e = fileio::writeFileAtomically(path, bytes); !e.empty())
    throw std::runtime_error(e);
}

// The budget model's figures for each pass and the whole frame.
void price(StyleFigure& f, const quality::StaticCost& cost) {
  f.cyclesPerPixel = cost.frameCyclesPerPixel;
  f.samplesPerPixel = cost.frame.samplesPerPixel;
  f.fitsBudget = cost.fits;
  f.overLimits = cost.overLimits;
  for (auto& p : f.passes)
    for (const auto& row : cost.frame.rows)
      if (row.pass == p.pass) {
        p.cyclesPerPixel = row.cyclesPerPixel;
        p.samplesPerPixel = row.samplesPerPixel;
      }
}

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  Options o = parse(argc, argv);
  nlohmann::json before;
  if (!o.before.empty()) before = nlohmann::json::parse(readText(o.before));
  std::string error;
  auto context = gles::HeadlessContext::create(error);
  if (!context) throw std::runtime_error(error);
  molecule::ReadResult read = molecule::readMolecule(o.molecule);
  if (!read.molecule) throw std::runtime_error(o.molecule + ": " + read.error);
  render::Scene scene = scene::sceneOf(*read.molecule);
  auto profile =
      budget::loadProfile(std::string(JCF_SOURCE_DIR) + "/configs/budgets/mid-range.json");
  if (!profile.ok()) throw std::runtime_error(profile.error());

  std::vector<std::unique_ptr<render::Renderer>> renderers;
  std::vector<quality::StaticCost> costs;
  std::vector<StyleUnderTest> styles;
  for (const auto& [name, file] : kStyles) {
    std::string path = std::string(JCF_SOURCE_DIR) + "/" + file;
    pipeline::CompileOutput compiled = quality::compileJcf(readText(path), path);
    costs.push_back(quality::staticCost(compiled, "", profile.profile()));
    renderers.push_back(render::Renderer::create(compiled.bundle, o.width, o.height, error));
    if (!renderers.back()) throw std::runtime_error(std::string(name) + ": " + error);
    styles.push_back({name, renderers.back().get()});
  }
  std::vector<StyleFigure> figures = measureInterleaved(styles, kBaseline, scene, o.rounds);
  for (std::size_t i = 0; i < figures.size(); ++i) price(figures[i], costs[i]);

  std::filesystem::create_directories(o.out);
  RunInfo info;
  info.molecule = o.molecule;
  info.atoms = scene.atoms.size();
  info.bonds = scene.connectors.size();
  info.width = o.width;
  info.height = o.height;
  info.rounds = o.rounds;
  info.baseline = kBaseline;
  info.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write(o.out + "/style_cost.json", toJson(info, figures).dump(2) + "\n");
  write(o.out + "/style_cost.md", toMarkdown(info, figures, before, o.beforeLabel));
  for (const auto& f : figures)
    std::printf("%-14s %8.1f ms  x%.2f  %6.1f cycles/px (mid-range)\n", f.name.c_str(), f.medianMs,
                f.ratioToBaseline, f.cyclesPerPixel);
  std::printf("style_cost: %.0f s, %s/style_cost.{json,md}\n", info.seconds, o.out.c_str());
  return 0;
}

}  // namespace
}  // namespace jcf::style_cost

int main(int argc, char** argv) {
  try {
    return jcf::style_cost::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "style_cost: %s\n", e.what());
    return 1;
  }
}
