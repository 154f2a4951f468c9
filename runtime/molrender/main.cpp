// molrender: draws a real molecule file with a bundle into a PNG, headless through EGL
// (surfaceless on Mesa; the same code on a device's EGL). The pipeline reads top to bottom:
// args -> bundle -> molecule -> scene -> context + renderer -> frames -> PNG.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/gles/headless_context.h"
#include "png_writer.h"
#include "jcf/render/renderer.h"
#include "molecule_scene.h"

namespace jcf::molrender {
// The EGL context lives until the process exits and is never destroyed: eglTerminate makes Mesa
// unload its driver (swrast_dri.so), whose remaining allocations LeakSanitizer then reports from
// an unknown module; no suppression can match them (evidence in tests/gles/gles_environment.cpp).
// Reachable through this external pointer, it is not a leak; the OS reclaims it at exit.
gles::HeadlessContext* keptContext = nullptr;
}  // namespace jcf::molrender

namespace {

const char* kUsage = R"(molrender - render a molecule with a JCF bundle, headless

Usage:
  molrender --bundle B --molecule FILE -o OUT.png [--size WxH] [--frames N] [--stats]

  --bundle B       a bundle written by `jcfc compile`
  --molecule FILE  .xyz, .mol/.sdf (V2000), .pdb/.ent, .cml
  -o OUT.png       the image (written atomically)
  --size WxH       output size in pixels (default 800x600)
  --frames N       render N frames (default 1); the last one is written
  --stats          print per-pass time of the last frame (glFinish-bracketed wall time) and
                   the mean frame time

Exit status: 0 written, 1 error (bad bundle, molecule, driver), 2 usage error.
)";

struct Options {
  std::string bundle, molecule, output;
  int width = 800, height = 600, frames = 1;
  bool stats = false;
};

bool parse(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) {
        error = a + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--bundle") {
      if (!value(o.bundle)) return false;
    } else if (a == "--molecule") {
      if (!value(o.molecule)) return false;
    } else if (a == "-o" || a == "--output") {
      if (!value(o.output)) return false;
    } else if (a == "--size") {
      if (!value(v)) return false;
      if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 1 ||
          o.height < 1 || o.width > 16384 || o.height > 16384) {
        error = "--size wants WxH with 1..16384, e.g. 800x600, got '" + v + "'";
        return false;
      }
    } else if (a == "--frames") {
      if (!value(v)) return false;
      if (std::sscanf(v.c_str(), "%d", &o.frames) != 1 || o.frames < 1 || o.frames > 100000) {
        error = "--frames wants 1..100000, got '" + v + "'";
        return false;
      }
    } else if (a == "--stats") {
      o.stats = true;
    } else {
      error = "unknown argument '" + a + "'";
      return false;
    }
  }
  if (o.bundle.empty() || o.molecule.empty() || o.output.empty()) {
    error = "--bundle, --molecule and -o are required";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::string error;
  if (!parse(argc, argv, options, error)) {
    std::cerr << "molrender: " << error << "\n\n" << kUsage;
    return 2;
  }
  jcf::bundle::ReadResult bundle = jcf::bundle::readBundleFile(options.bundle);
  if (!bundle.bundle) {
    std::cerr << "molrender: " << bundle.error << "\n";
    return 1;
  }
  jcf::molecule::ReadResult molecule = jcf::molecule::readMolecule(options.molecule);
  if (!molecule.molecule) {
    std::cerr << "molrender: " << molecule.error << "\n";
    return 1;
  }
  if (molecule.molecule->atoms.empty()) {
    std::cerr << "molrender: " << options.molecule << ": the file has no atoms\n";
    return 1;
  }
  jcf::render::Scene scene = jcf::molrender::sceneOf(*molecule.molecule);
  auto context = jcf::gles::HeadlessContext::create(error);
  if (!context) {
    std::cerr << "molrender: no OpenGL ES 3 context: " << error << "\n";
    return 1;
  }
  jcf::molrender::keptContext = new jcf::gles::HeadlessContext(std::move(*context));
  auto renderer =
      jcf::render::Renderer::create(*bundle.bundle, options.width, options.height, error);
  if (!renderer) {
    std::cerr << "molrender: " << options.bundle << ": " << error << "\n";
    return 1;
  }
  auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < options.frames; ++f) {
    error = renderer->render(scene, options.stats && f + 1 == options.frames);
    if (!error.empty()) {
      std::cerr << "molrender: " << error << "\n";
      return 1;
    }
  }
  std::vector<std::uint8_t> rgba = renderer->readOutput();
  double total =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  error = jcf::molrender::writePng(options.output, options.width, options.height, rgba);
  if (!error.empty()) {
    std::cerr << "molrender: " << error << "\n";
    return 1;
  }
  std::cout << options.output << ": " << molecule.molecule->atoms.size() << " atoms, "
            << molecule.molecule->bonds.size() << " bonds, " << options.width << "x"
            << options.height << ", " << bundle.bundle->passes.size() << " passes\n";
  if (options.stats) {
    for (const auto& t : renderer->timings())
      std::printf("  pass %-24s %8.2f ms\n", t.pass.c_str(), t.milliseconds);
    std::printf("  frame time %.2f ms (mean of %d, including readback)\n", total / options.frames,
                options.frames);
  }
  return 0;
}
