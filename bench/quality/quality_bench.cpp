// quality_bench: run time against error of the post effects and the impostors
// (docs/accuracy.md, "Run time against error"). For each sweep point it measures the GPU
// time on llvmpipe as a ratio to the Scientific style (interleaved frames, medians), prices the
// variant with the budget model on the mid-range profile, and holds the image against its
// reference (reference/: ray-traced AO, the thin-lens accumulation buffer, analytic spheres,
// shadow rays). Writes bench/results/quality_{ssao,dof,impostor,shadow}.json, quality_*.png
// and quality.md.
//
//   build/bin/quality_bench [--out DIR] [--frames N] [--quick] [--only EFFECT]
// --only runs one sweep (ssao, dof, impostor, shadow) and writes the others' files empty: give
// it an --out of its own.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "config_variants.h"
#include "frame_timing.h"
#include "jcf/gles/headless_context.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/reference/accumulation_buffer.h"
#include "jcf/reference/ambient_occlusion.h"
#include "jcf/reference/near_band.h"
#include "jcf/reference/post_readback.h"
#include "jcf/render/readback.h"
#include "jcf/scene/molecule_scene.h"
#include "quality_report.h"
#include "shadow_sweep.h"
#include "static_cost.h"

namespace jcf::quality {
namespace {

constexpr int kErrorSize = 192;  // images held against the references
constexpr int kTimeSize = 384;   // images timed
constexpr const char* kMolecule = "/usr/share/pymol/test/dat/3al1.pdb";
constexpr double kAoTolerance = 0.1, kDofTolerance = 0.05, kNormalToleranceDegrees = 2;
constexpr int kAoRays = 512, kLensSamples = 128;

std::string fmt(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

struct Options {
  std::string out = std::string(JCF_SOURCE_DIR) + "/bench/results";
  int frames = 9;
  bool quick = false;
  std::string only;  // one of ssao, dof, impostor, shadow: run that section alone
  bool runs(const char* section) const { return only.empty() || only == section; }
};

struct Bench {
  Options options;
  render::Scene scene;
  budget::Profile profile;
  nlohmann::json scientific;
  bundle::Bundle scientificBundle;
  std::unique_ptr<render::Renderer> baseline;  // Scientific at kTimeSize
  std::vector<QualityPoint> points;

  std::unique_ptr<render::Renderer> rendererOf(const bundle::Bundle& b, int size) {
    std::string error;
    auto r = render::Renderer::create(b, size, size, error);
    if (!r) throw std::runtime_error(error);
    return r;
  }
  static std::string text(const nlohmann::json& j) { return j.dump(2); }

  // Time and static cost of Scientific + `effect`.
  void timeAndCost(QualityPoint& p, const nlohmann::json& effect) {
    pipeline::CompileOutput c = compileJcf(text(withPostEffect(scientific, effect)), "fx.json");
    StaticCost cost = staticCost(c, "fx.", profile);
    p.effectCyclesPerPixel = cost.effectCyclesPerPixel;
    p.frameCyclesPerPixel = cost.frameCyclesPerPixel;
    p.programCycles = cost.programCycles;
    p.fitsBudget = cost.fits;
    p.overLimits = cost.overLimits;
    auto timed = rendererOf(c.bundle, kTimeSize);
    setTime(p, interleavedRatio(*timed, *baseline, scene, options.frames));
  }
  static void setTime(QualityPoint& p, const TimingRatio& t) {
    p.timeRatio = t.ratio;
    p.frameMs = t.medianMs;
    p.baselineMs = t.baselineMedianMs;
  }

  void ssao() {
    nlohmann::json base = overLit(scientific);
    bundle::Bundle sharp = compileJcf(text(base), "overlit.json").bundle;
    auto camera = reference::PixelCamera::frame(sharp.camera, scene, kErrorSize, kErrorSize);
    auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
    reference::AoOptions ao;
    ao.rays = kAoRays;
    ao.radius = 1.0;  // the JCF default radius, used by every point
    auto start = std::chrono::steady_clock::now();
    reference::AoImage truth = reference::referenceAmbientOcclusion(tracer, camera, ao);
    std::printf("ssao reference: %d rays x %d^2 px in %.1f s\n", kAoRays, kErrorSize,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::vector<int> samples{4, 8, 16, 32, 64, 128, 256};
    if (options.quick) samples = {4, 16, 64};
    struct Variant {
      int blur;
      const char* resolution;
    };
    std::vector<std::pair<int, Variant>> sweep;
    for (int n : samples)
      for (Variant v :
           {Variant{0, "full"}, Variant{4, "full"}, Variant{0, "half"}, Variant{4, "half"}})
        sweep.push_back({n, v});
    for (int blur : {2, 6, 8}) sweep.push_back({16, Variant{blur, "full"}});
    for (const auto& [n, v] : sweep) {
      QualityPoint p;
      p.effect = "ssao";
      p.samples = n;
      p.blur = v.blur;
      p.resolution = v.resolution;
      p.tolerance = kAoTolerance;
      p.label =
          std::to_string(n) + " samples, blur " + std::to_string(v.blur) + ", " + v.resolution;
      bool blurSweep = n == 16 && (v.blur == 2 || v.blur == 6 || v.blur == 8);
      p.series = blurSweep ? "16 samples, blur 2/6/8, full"
                           : "blur " + std::to_string(v.blur) + ", " + v.resolution;
      nlohmann::json effect = ssaoEffect(n, v.blur, v.resolution);
      timeAndCost(p, effect);
      bundle::Bundle measured = compileJcf(text(withPostEffect(base, effect)), "ssao.json").bundle;
      auto r = rendererOf(measured, kErrorSize);
      if (std::string e = r->render(scene); !e.empty()) throw std::runtime_error(e);
      reference::AppliedOcclusion applied = reference::appliedOcclusion(*r);
      std::vector<std::uint8_t> mask(truth.hit.size());
      for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = truth.hit[i] && applied.valid[i];
      p.error = reference::compareScalar(applied.occlusion, truth.occlusion, mask, kAoTolerance);
      if (points.empty() || points.back().effect != "ssao") {
        std::vector<double> none(truth.occlusion.size(), 0.0);
        noAoError = reference::compareScalar(none, truth.occlusion, mask, kAoTolerance);
      }
      std::printf("ssao %-28s time x%.3f (%.2f / %.2f ms)  cycles/px %.1f  RMSE %.4f\n",
                  p.label.c_str(), p.timeRatio, p.frameMs, p.baselineMs, p.effectCyclesPerPixel,
                  p.error.rmse);
      points.push_back(p);
    }
  }
  reference::ErrorStats noAoError;

  void dof() {
    nlohmann::json base = perspective(scientific);
    bundle::Bundle sharpBundle = compileJcf(text(base), "perspective.json").bundle;
    auto sharp = rendererOf(sharpBundle, kErrorSize);
    render::FrameCamera camera = render::frameScene(sharpBundle.camera, scene, 1.0f);
    if (std::string e = sharp->render(scene); !e.empty()) throw std::runtime_error(e);
    reference::ColorImage pinhole = reference::colorImageOf(sharp->readOutputImage());
    auto pixels = reference::PixelCamera::frame(sharpBundle.camera, scene, kErrorSize, kErrorSize);
    auto tracer = reference::RayTracer::inViewSpace(scene, pixels.camera().view);
    // The protein does not fill its bounding sphere: its visible surface starts well behind
    // t = 0 (the near+far set's near layer [0, 0.2) holds none of it). The near set puts the
    // front quarter of the visible surface (TR1 at its quartile, rounded up to 0.05) in the
    // near layer over an in-focus rest: its silhouettes are where the near compose shows.
    std::vector<double> visible;
    for (int y = 0; y < kErrorSize; ++y)
      for (int x = 0; x < kErrorSize; ++x)
        if (auto hit = tracer.nearest(pixels.pixelRay(x, y)))
          visible.push_back((-hit->position.z - camera.nearPlane) /
                            (camera.farPlane - camera.nearPlane));
    std::sort(visible.begin(), visible.end());
    double front = visible.empty() ? 0 : visible.front();
    double quartile = visible.empty() ? 0.2 : visible[visible.size() / 4];
    double tr1 = std::ceil(quartile * 20) / 20;
    std::array<double, 4> nearOnly{std::max(0.0, tr1 - 0.1), tr1, 1, 1};
    char nearName[64];
    std::snprintf(nearName, sizeof nearName, "near [%g,%g,1,1]", nearOnly[0], nearOnly[1]);
    depthNote = "visible surface from t = " + fmt(front, 3) + ", quartile " + fmt(quartile, 3) +
                ", median " + fmt(visible.empty() ? 0 : visible[visible.size() / 2], 3);
    std::printf("dof: %s\n", depthNote.c_str());
    std::vector<std::pair<std::string, std::array<double, 4>>> layerSets{
        {"paper [0,0,0.7,0.9]", {0, 0, 0.7, 0.9}},
        {"near+far [0.1,0.2,0.4,0.6]", {0.1, 0.2, 0.4, 0.6}},
        {nearName, nearOnly}};
    std::vector<double> sigmas{1, 2, 4, 8};
    if (options.quick) sigmas = {2, 4};
    for (const auto& [layerName, borders] : layerSets)
      for (double sigma : sigmas) {
        reference::DofLayers layers{borders, sigma, sigma};
        reference::ThinLens lens = reference::thinLensFor(layers, camera.nearPlane, camera.farPlane,
                                                          camera.projScale[1], kErrorSize);
        std::string error;
        reference::ColorImage truth =
            reference::accumulateThinLens(*sharp, scene, lens, kLensSamples, error);
        if (!error.empty()) throw std::runtime_error(error);
        reference::ErrorStats none =
            reference::compareRgb(pinhole.rgb, truth.rgb, {}, kDofTolerance);
        // The band of a CoC radius either side of the near layer's silhouettes.
        std::vector<std::uint8_t> band;
        reference::ErrorStats noneBand;
        if (borders[1] > 0) {
          band =
              reference::borderBand(reference::nearLayerPixels(pixels, tracer, borders[1]),
                                    kErrorSize, kErrorSize, static_cast<int>(std::ceil(2 * sigma)));
          noneBand = reference::compareRgb(pinhole.rgb, truth.rgb, band, kDofTolerance);
        }
        noDofErrors.push_back(layerName + ", sigma " + std::to_string(static_cast<int>(sigma)) +
                              ": the sharp image scores RMSE " + std::to_string(none.rmse) +
                              (band.empty()
                                   ? std::string()
                                   : ", near band " + std::to_string(noneBand.rmse) + " on " +
                                         std::to_string(noneBand.pixels) + " px") +
                              " (lens focus " + std::to_string(lens.focusDistance) +
                              " A, aperture " + std::to_string(lens.aperture) + " A)");
        for (const char* resolution : {"full", "half"}) {
          QualityPoint p;
          p.effect = "dof";
          p.sigma = sigma;
          p.layers = layerName;
          p.resolution = resolution;
          p.tolerance = kDofTolerance;
          char label[128];
          std::snprintf(label, sizeof label, "%s, sigma %g, %s", layerName.c_str(), sigma,
                        resolution);
          p.label = label;
          p.series = layerName + ", " + resolution;
          nlohmann::json effect = dofEffect(borders, sigma, resolution);
          timeAndCost(p, effect);
          bundle::Bundle measured =
              compileJcf(text(withPostEffect(base, effect)), "dof.json").bundle;
          auto r = rendererOf(measured, kErrorSize);
          if (std::string e = r->render(scene); !e.empty()) throw std::runtime_error(e);
          reference::ColorImage image = reference::colorImageOf(r->readOutputImage());
          p.error = reference::compareRgb(image.rgb, truth.rgb, {}, kDofTolerance);
          if (noneBand.pixels > 0) {
            p.hasBand = true;
            p.bandError = reference::compareRgb(image.rgb, truth.rgb, band, kDofTolerance);
          }
          std::printf("dof %-40s time x%.3f (%.2f / %.2f ms)  cycles/px %.1f  RMSE %.4f%s\n",
                      p.label.c_str(), p.timeRatio, p.frameMs, p.baselineMs, p.effectCyclesPerPixel,
                      p.error.rmse,
                      p.hasBand ? (", band " + fmt(p.bandError.rmse, 4)).c_str() : "");
          points.push_back(p);
        }
      }
  }
  std::vector<std::string> noDofErrors;
  std::string depthNote;

  // The sphere and cylinder impostors against the analytic surfaces: coverage and normals.
  void impostors() {
    for (bool ortho : {true, false}) {
      nlohmann::json style = ortho ? scientific : perspective(scientific);
      // An SSAO chain makes the surface pass write its normals (scene.normal). Coverage comes
      // from the over-lit colour over black (the normal target is cleared with the background
      // colour at alpha 1, so its alpha does not tell background from surface).
      nlohmann::json withNormals = withPostEffect(overLit(style), ssaoEffect(4, 0, "full"));
      bundle::Bundle b = compileJcf(text(withNormals), "normals.json").bundle;
      auto r = rendererOf(b, kErrorSize);
      if (std::string e = r->render(scene); !e.empty()) throw std::runtime_error(e);
      reference::NormalImage gpu = reference::readNormals(*r);
      render::TargetImage colour = render::readTargetNamed(*r, "scene.color");
      for (std::size_t i = 0; i < gpu.covered.size(); ++i)
        gpu.covered[i] =
            (colour.rgba[i * 4] | colour.rgba[i * 4 + 1] | colour.rgba[i * 4 + 2]) != 0;
      auto camera = reference::PixelCamera::frame(b.camera, scene, kErrorSize, kErrorSize);
      auto tracer = reference::RayTracer::inViewSpace(scene, camera.camera().view);
      std::vector<double> angle(gpu.normal.size(), 0.0), zero(gpu.normal.size(), 0.0);
      std::vector<std::uint8_t> both(gpu.normal.size(), 0);
      std::size_t mismatched = 0, covered = 0;
      for (int y = 0; y < kErrorSize; ++y)
        for (int x = 0; x < kErrorSize; ++x) {
          auto i = static_cast<std::size_t>(y * kErrorSize + x);
          auto hit = tracer.nearest(camera.pixelRay(x, y));
          bool gpuCovers = gpu.covered[i] != 0;
          if (hit || gpuCovers) ++covered;
          if (static_cast<bool>(hit) != gpuCovers) ++mismatched;
          if (!hit || !gpuCovers) continue;
          both[i] = 1;
          double c = glm::dot(glm::normalize(gpu.normal[i]), hit->normal);
          angle[i] = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979;
        }
      QualityPoint p;
      p.effect = "impostor";
      p.resolution = "full";
      p.label = ortho ? "impostors, orthographic (Scientific)" : "impostors, perspective 35 deg";
      p.series = p.label;
      p.tolerance = kNormalToleranceDegrees;
      p.error = reference::compareScalar(angle, zero, both, kNormalToleranceDegrees);
      silhouette.push_back(p.label + ": " + std::to_string(mismatched) + " of " +
                           std::to_string(covered) + " covered pixels differ in coverage (" +
                           std::to_string(100.0 * static_cast<double>(mismatched) /
                                          static_cast<double>(std::max<std::size_t>(covered, 1))) +
                           " %)");
      if (ortho) {
        pipeline::CompileOutput c = compileJcf(text(scientific), "scientific.json");
        StaticCost cost = staticCost(c, "", profile);
        p.timeRatio = 1;
        p.frameCyclesPerPixel = cost.frameCyclesPerPixel;
        p.fitsBudget = cost.fits;
        p.overLimits = cost.overLimits;
      } else {
        pipeline::CompileOutput c = compileJcf(text(style), "perspective.json");
        StaticCost cost = staticCost(c, "", profile);
        p.frameCyclesPerPixel = cost.frameCyclesPerPixel;
        p.fitsBudget = cost.fits;
        p.overLimits = cost.overLimits;
        auto timed = rendererOf(c.bundle, kTimeSize);
        setTime(p, interleavedRatio(*timed, *baseline, scene, options.frames));
      }
      std::printf("%s: normal RMSE %.3f deg, max %.3f deg; %s\n", p.label.c_str(), p.error.rmse,
                  p.error.maxError, silhouette.back().c_str());
      points.push_back(p);
    }
  }
  std::vector<std::string> silhouette;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      o.out = argv[++i];
    else if (a == "--frames" && i + 1 < argc)
      o.frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--quick")
      o.quick = true;
    else if (a == "--only" && i + 1 < argc)
      o.only = argv[++i];
    else
      throw std::runtime_error(
          "usage: quality_bench [--out DIR] [--frames N] [--quick] "
          "[--only ssao|dof|impostor|shadow]");
  }
  return o;
}

int run(int argc, char** argv) {
  auto wallStart = std::chrono::steady_clock::now();
  Bench bench;
  bench.options = parse(argc, argv);
  std::string error;
  auto context = gles::HeadlessContext::create(error);
  if (!context) throw std::runtime_error(error);
  molecule::ReadResult read = molecule::readMolecule(kMolecule);
  if (!read.molecule) throw std::runtime_error(std::string(kMolecule) + ": " + read.error);
  bench.scene = scene::sceneOf(*read.molecule);
  auto profile =
      budget::loadProfile(std::string(JCF_SOURCE_DIR) + "/configs/budgets/mid-range.json");
  if (!profile.ok()) throw std::runtime_error(std::get<1>(profile.value));
  bench.profile = profile.profile();
  bench.scientific = loadStyle(std::string(JCF_SOURCE_DIR) + "/configs/scientific.json");
  bench.scientificBundle = compileJcf(Bench::text(bench.scientific), "scientific.json").bundle;
  bench.baseline = bench.rendererOf(bench.scientificBundle, kTimeSize);

  if (bench.options.runs("ssao")) bench.ssao();
  if (bench.options.runs("dof")) bench.dof();
  if (bench.options.runs("impostor")) bench.impostors();
  ShadowSweep shadows;
  if (bench.options.runs("shadow")) {
    ShadowSweepInput in;
    in.molecule = &bench.scene;
    in.profile = &bench.profile;
    in.scientific = bench.scientific;
    in.baseline = bench.baseline.get();
    in.frames = bench.options.frames;
    in.errorSize = kErrorSize;
    in.timeSize = kTimeSize;
    in.quick = bench.options.quick;
    shadows = shadowSweep(in);
    bench.points.insert(bench.points.end(), shadows.points.begin(), shadows.points.end());
  }
  auto& points = bench.points;
  for (const char* effect : {"ssao", "dof", "impostor"}) markFront(points, effect);
  // A hard and a soft shadow are held against different references (a point and a disc light).
  markFront(points, "shadow",
            [](const QualityPoint& a, const QualityPoint& b) { return a.shadow == b.shadow; });
  // RMSE differences below kNoise are within the run-to-run spread of the estimates.
  constexpr double kNoise = 0.002;
  int ssaoDefault = chooseDefault(points, "ssao", kNoise, [](const QualityPoint&) { return true; });
  // DoF: the layers and blur are the designer's look, not a quality knob; what the engine
  // chooses is the layer resolution, at the paper's layers and the JCF's default sigma 4.
  int dofDefault = chooseDefault(points, "dof", kNoise, [](const QualityPoint& p) {
    return p.layers.rfind("paper", 0) == 0 && p.sigma == 4;
  });
  // Shadows: RMSE in 1/255 steps; a hard and a soft pick (the JCF's defaults per mode). The
  // noise is how much the error wiggles between neighbouring soft tap counts (the fixed Vogel
  // pattern against the scene, up to 0.15 steps in the sweep): no reason to pay more.
  constexpr double kShadowNoise = 0.15;
  int hardDefault = chooseDefault(points, "shadow", kShadowNoise,
                                  [](const QualityPoint& p) { return p.shadow == "hard"; });
  int softDefault = chooseDefault(points, "shadow", kShadowNoise,
                                  [](const QualityPoint& p) { return p.shadow == "soft"; });
  const std::string& out = bench.options.out;
  std::string about = "molecule " + std::string(kMolecule) + " (" +
                      std::to_string(bench.scene.atoms.size()) + " atoms, " +
                      std::to_string(bench.scene.connectors.size()) + " bonds); errors at " +
                      std::to_string(kErrorSize) + "^2, times at " + std::to_string(kTimeSize) +
                      "^2, " + std::to_string(bench.options.frames) +
                      " interleaved frames per point; budget profile mid-range";
  const Options& o = bench.options;
  if (o.runs("ssao"))
    writeJson(
        out + "/quality_ssao.json", points, "ssao",
        about + "; SSAO radius 1 A against " + std::to_string(kAoRays) + " cosine-weighted rays");
  if (o.runs("dof"))
    writeJson(out + "/quality_dof.json", points, "dof",
              about + "; five-layer DoF against a " + std::to_string(kLensSamples) +
                  "-sample accumulation-buffer thin lens");
  if (o.runs("impostor"))
    writeJson(out + "/quality_impostor.json", points, "impostor",
              about + "; impostor normals (degrees) against the analytic surfaces");
  if (o.runs("shadow"))
    writeJson(out + "/quality_shadow.json", points, "shadow",
              about +
                  "; Scientific's key light moved to [1, 1.5, 2] casting the shadow, "
                  "against shadow rays (soft: 16 x 16 over a 0.05 rad disc), RMSE in "
                  "1/255 steps; second error: the accuracy tests' small scene at 192 x 160");
  std::string plotSsao =
      o.runs("ssao")
          ? writePlot(out, points, "ssao",
                      "SSAO: error against run time (labels: samples; Bn: blur size at 16 samples)",
                      "RMSE of applied occlusion vs ray-traced AO")
          : "";
  std::string plotDof = o.runs("dof")
                            ? writePlot(out, points, "dof",
                                        "Five-layer DoF: error against run time (labels: sigma px)",
                                        "RMSE of colour vs thin-lens accumulation")
                            : "";
  std::string plotShadow =
      o.runs("shadow")
          ? writePlot(out, points, "shadow",
                      "Shadow maps: error against run time (labels: soft taps; hard: map size)",
                      "RMSE (1/255) vs shadow rays, 3al1")
          : "";
  double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

  std::ostringstream md;
  md << "# Run time against error (quality_bench)\n\n"
     << "Written by `scripts/bench-quality` (`build/bin/quality_bench`); what each reference is "
        "and how to read the figures: [docs/accuracy.md](../../docs/accuracy.md). "
     << about
     << ". Time ratio = median over interleaved frame pairs of (frame time of Scientific + "
        "the effect) / (frame time of plain Scientific, `configs/scientific.json`, the frame "
        "right after), Mesa llvmpipe (2 shared cores: ratios, not absolute times). Static cost = "
        "the budget "
        "model (`compiler/budget`) on `configs/budgets/mid-range.json`. Whole run: "
     << fmt(seconds, 0) << " s.\n\n";
  if (o.runs("ssao")) {
    md << "## Ambient occlusion\n\n![SSAO](quality_ssao.png)\n\n"
       << plotSsao << "\n\n"
       << "No SSAO at all (occlusion 0) scores RMSE " << fmt(bench.noAoError.rmse, 4)
       << " on the same pixels.\n\n"
       << markdownTable(points, "ssao") << "\n";
    if (ssaoDefault >= 0) {
      const auto& p = points[static_cast<std::size_t>(ssaoDefault)];
      md << "**Pick for mid-range: " << p.label << "**: of the points whose whole frame "
         << "(Scientific + SSAO) passes every mid-range limit, the statically cheapest within "
         << fmt(kNoise, 3) << " RMSE of the least error"
         << (p.onFront ? " (it is on the measured front)" : "") << ".\n\n";
      // What the JCF ships when a config sets nothing (docs/jcf.md), against the pick.
      for (const auto& shipped : points)
        if (shipped.effect == "ssao" && shipped.label == "16 samples, blur 4, full")
          md << "**Shipped default: " << shipped.label << "** (the paper's 16 samples and 4 x 4 "
             << "blur): RMSE " << fmt(shipped.error.rmse, 4) << ", "
             << fmt(shipped.effectCyclesPerPixel, 1) << " cycles/px, time x"
             << fmt(shipped.timeRatio, 2) << ", against the pick's " << fmt(p.error.rmse, 4) << ", "
             << fmt(p.effectCyclesPerPixel, 1) << " cycles/px, x" << fmt(p.timeRatio, 2)
             << ". Why it stays: docs/accuracy.md, \"Chosen defaults\".\n\n";
    } else {
      md << "**No SSAO point fits the mid-range budget.**\n\n";
    }
  }
  if (o.runs("dof")) {
    md << "## Depth of field\n\n![DoF](quality_dof.png)\n\n" << plotDof << "\n\n";
    md << "Protein depth (normalized, pinhole): " << bench.depthNote << ".\n\n";
    for (const auto& line : bench.noDofErrors) md << "- " << line << "\n";
    md << "\n" << markdownTable(points, "dof") << "\n";
    if (dofDefault >= 0) {
      const auto& p = points[static_cast<std::size_t>(dofDefault)];
      md << "**Pick and shipped default for the layer resolution: " << p.resolution << "** ("
         << p.label
         << "): at the paper's layers and the default sigma 4, the statically cheapest point "
            "within "
         << fmt(kNoise, 3) << " RMSE of the least error that passes every mid-range limit"
         << (p.onFront ? " (on the measured front)" : "") << ".\n\n";
    }
  }
  if (o.runs("impostor")) {
    md << "## Impostors against exact spheres and cylinders\n\n"
       << "Error = angle between the impostor's normal (read back from `scene.normal`, RGBA8) "
          "and the analytic normal, degrees, on pixels both cover; tolerance "
       << fmt(kNormalToleranceDegrees, 0) << " deg.\n\n";
    for (const auto& line : bench.silhouette) md << "- " << line << "\n";
    md << "\n" << markdownTable(points, "impostor") << "\n";
  }
  if (o.runs("shadow"))
    md << shadowSection(points, shadows, hardDefault, softDefault, kShadowNoise, plotShadow);
  // --only writes its section beside the whole run's summary, never over it.
  std::string summary = out + (o.only.empty() ? "/quality.md" : "/quality_" + o.only + ".md");
  std::ofstream(summary) << md.str();
  std::printf("quality_bench: %zu points in %.0f s, summary %s\n", points.size(), seconds,
              summary.c_str());
  return 0;
}

}  // namespace
}  // namespace jcf::quality

int main(int argc, char** argv) {
  try {
    return jcf::quality::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quality_bench: %s\n", e.what());
    return 1;
  }
}
