// The runtime soak (scripts/bench-soak, docs/runtime.md "Soak"): many frames of each bundle in
// one process, the camera orbiting and every movable light moving on every frame, as an app
// does while a user drags. Fails (exit 1) on any GL error or on resident memory that grows more
// than --max-growth percent after the warm-up; writes the figures as JSON.
//
//   runtime_soak --frames N [--warmup N] [--size WxH] [--max-growth PCT] [--out FILE.json]
//                --molecule FILE BUNDLE...
#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/gles/headless_context.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/render/renderer.h"
#include "jcf/scene/molecule_scene.h"
#include "jcf/scene/orbit.h"

namespace {

using namespace jcf;
using Clock = std::chrono::steady_clock;

struct Options {
  int frames = 10000;
  int warmup = 500;
  int width = 320, height = 240;
  double maxGrowthPercent = 5.0;
  std::string out, molecule;
  std::vector<std::string> bundles;
};

// Resident set size from /proc/self/statm (pages), in KiB.
long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * 4;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--frames" && hasValue) {
      o.frames = std::atoi(argv[++i]);
    } else if (a == "--warmup" && hasValue) {
      o.warmup = std::atoi(argv[++i]);
    } else if (a == "--size" && hasValue) {
      if (std::sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2) return false;
    } else if (a == "--max-growth" && hasValue) {
      o.maxGrowthPercent = std::atof(argv[++i]);
    } else if (a == "--out" && hasValue) {
      o.out = argv[++i];
    } else if (a == "--molecule" && hasValue) {
      o.molecule = argv[++i];
    } else if (a.rfind("--", 0) == 0) {
      return false;
    } else {
      o.bundles.push_back(a);
    }
  }
  return o.frames > o.warmup && o.warmup >= 0 && o.width > 0 && o.height > 0 &&
         !o.molecule.empty() && !o.bundles.empty();
}

struct SoakResult {
  int glErrors = 0;
  std::string firstError;
  long residentAfterWarmup = 0, residentMax = 0, residentFinal = 0;
  double msPerFrame = 0;
  int movableLights = 0;
};

// Frame f's orbit and light positions: a full turn every 720 frames, a slow nod, lights circling.
void moveEverything(render::Renderer& renderer, int f) {
  for (const bundle::RuntimeLight& l : renderer.bundle().lights) {
    if (!l.movable) continue;
    const float t = 0.013f * static_cast<float>(f) + static_cast<float>(l.slot);
    renderer.setLight(l.slot, {2 * std::cos(t), 1.5f * std::sin(0.7f * t), 2 + std::sin(t)},
                      l.color);
  }
}

SoakResult soak(render::Renderer& renderer, const render::Scene& scene, const Options& o) {
  SoakResult r;
  for (const auto& l : renderer.bundle().lights) r.movableLights += l.movable ? 1 : 0;
  const render::FrameCamera camera = render::frameScene(
      renderer.bundle().camera, scene, static_cast<float>(o.width) / static_cast<float>(o.height));
  constexpr float kRadians = 3.14159265358979f / 180.0f;
  Clock::time_point start = Clock::now();
  for (int f = 0; f < o.frames; ++f) {
    if (f == o.warmup) {
      r.residentAfterWarmup = residentKiB();
      start = Clock::now();
    }
    moveEverything(renderer, f);
    const float azimuth = 0.5f * static_cast<float>(f),
                elevation = 20 * std::sin(0.01f * static_cast<float>(f));
    const render::Scene turned =
        scene::orbited(scene, camera.view, -azimuth * kRadians, -elevation * kRadians);
    std::string error = renderer.render(turned);
    if (const GLenum gl = glGetError(); error.empty() && gl != GL_NO_ERROR)
      error = "glGetError " + std::to_string(gl);
    if (!error.empty()) {
      if (r.glErrors++ == 0) r.firstError = "frame " + std::to_string(f) + ": " + error;
    }
    if (f >= o.warmup && f % 100 == 0) r.residentMax = std::max(r.residentMax, residentKiB());
  }
  glFinish();
  r.msPerFrame = std::chrono::duration<double, std::milli>(Clock::now() - start).count() /
                 (o.frames - o.warmup);
  r.residentFinal = residentKiB();
  r.residentMax = std::max(r.residentMax, r.residentFinal);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::cerr << "usage: runtime_soak --frames N [--warmup N] [--size WxH] [--max-growth PCT] "
                 "[--out FILE.json] --molecule FILE BUNDLE...\n";
    return 2;
  }
  std::string error;
  auto context = gles::HeadlessContext::create(error);
  if (!context) {
    std::cerr << "runtime_soak: no OpenGL ES 3 context: " << error << "\n";
    return 1;
  }
  const molecule::ReadResult read = molecule::readMolecule(o.molecule);
  if (!read.molecule) {
    std::cerr << "runtime_soak: " << read.error << "\n";
    return 1;
  }
  const render::Scene scene = scene::sceneOf(*read.molecule);
  nlohmann::ordered_json figures = {
      {"frames", o.frames},
      {"warmup", o.warmup},
      {"size", std::to_string(o.width) + "x" + std::to_string(o.height)},
      {"molecule", o.molecule.substr(o.molecule.rfind('/') + 1)},
      {"renderer", context->renderer()},
      {"maxGrowthPercent", o.maxGrowthPercent},
      {"bundles", nlohmann::ordered_json::array()}};
  bool ok = true;
  for (const std::string& path : o.bundles) {
    bundle::ReadResult b = bundle::readBundleFile(path);
    if (!b.bundle) {
      std::cerr << "runtime_soak: " << path << ": " << b.error << "\n";
      return 1;
    }
    auto renderer = render::Renderer::create(*b.bundle, o.width, o.height, error);
    if (!renderer) {
      std::cerr << "runtime_soak: " << path << ": " << error << "\n";
      return 1;
    }
    const SoakResult r = soak(*renderer, scene, o);
    const double growth = 100.0 * static_cast<double>(r.residentMax - r.residentAfterWarmup) /
                          static_cast<double>(r.residentAfterWarmup);
    const bool passed = r.glErrors == 0 && growth <= o.maxGrowthPercent;
    ok = ok && passed;
    const std::string name = path.substr(path.rfind('/') + 1);
    std::printf(
        "%-24s %d frames, %d movable lights: %.2f ms/frame, resident %ld KiB after "
        "warm-up, %ld max (%+.2f %%), %d GL errors%s%s\n",
        name.c_str(), o.frames, r.movableLights, r.msPerFrame, r.residentAfterWarmup, r.residentMax,
        growth, r.glErrors, r.firstError.empty() ? "" : ", first: ", r.firstError.c_str());
    std::fflush(stdout);  // a style's line as it ends: the whole run takes minutes
    figures["bundles"].push_back({{"bundle", name},
                                  {"movableLights", r.movableLights},
                                  {"msPerFrame", std::round(r.msPerFrame * 1000) / 1000},
                                  {"residentKiBAfterWarmup", r.residentAfterWarmup},
                                  {"residentKiBMax", r.residentMax},
                                  {"residentKiBFinal", r.residentFinal},
                                  {"growthPercent", std::round(growth * 100) / 100},
                                  {"glErrors", r.glErrors},
                                  {"passed", passed}});
  }
  if (!o.out.empty()) std::ofstream(o.out) << figures.dump(2) << "\n";
  return ok ? 0 : 1;
}
