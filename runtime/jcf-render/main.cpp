// jcf-render: draws real molecule files with bundles into a PNG, headless through EGL
// (surfaceless on Mesa; the same code on a device's EGL). The pipeline reads top to bottom:
// args -> bundles -> molecules -> scenes -> context + renderers -> frames -> image -> PNG.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "contact_sheet.h"
#include "jcf/bundle/codec.h"
#include "jcf/fileio/atomic_write.h"
#include "jcf/gles/headless_context.h"
#include "jcf/gles/program_cache.h"
#include "jcf/render/camera.h"
#include "jcf/render/renderer.h"
#include "jcf/scene/molecule_scene.h"
#include "jcf/scene/orbit.h"
#include "options.h"
#include "png_writer.h"

namespace jcf::render_cli {
// The EGL context lives until the process exits and is never destroyed: eglTerminate makes Mesa
// unload its driver (swrast_dri.so), whose remaining allocations LeakSanitizer then reports from
// an unknown module; no suppression can match them (evidence in tests/gles/gles_environment.cpp).
// Reachable through this external pointer, it is not a leak; the OS reclaims it at exit.
gles::HeadlessContext* keptContext = nullptr;
}  // namespace jcf::render_cli

namespace {

using namespace jcf;
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct LoadedMolecule {
  render::Scene scene;
  std::size_t atoms = 0, bonds = 0;
};

std::optional<LoadedMolecule> loadMolecule(const std::string& path, int model, std::string& error) {
  molecule::ReadOptions options;
  options.model = model;
  molecule::ReadResult read = molecule::readMolecule(path, options);
  for (const std::string& warning : read.warnings)
    std::cerr << "jcf-render: warning: " << warning << "\n";
  if (!read.molecule) {
    error = read.error;
    return std::nullopt;
  }
  if (read.molecule->atoms.empty()) {
    error = path + ": the file has no atoms";
    return std::nullopt;
  }
  return LoadedMolecule{scene::sceneOf(*read.molecule), read.molecule->atoms.size(),
                        read.molecule->bonds.size()};
}

// Renders `frames` frames of `scene` and returns the last; prints timings with `stats`.
std::optional<render_cli::Image> renderFrames(render::Renderer& renderer,
                                              const render::Scene& scene,
                                              const render_cli::Options& o, std::string& error) {
  const auto start = Clock::now();
  for (int f = 0; f < o.frames; ++f) {
    error = renderer.render(scene, o.stats && f + 1 == o.frames);
    if (!error.empty()) return std::nullopt;
  }
  render_cli::Image image;
  image.width = renderer.width();
  image.height = renderer.height();
  image.rgba = renderer.readOutput();
  const double total = millisecondsSince(start);
  if (o.stats) {
    for (const auto& t : renderer.timings())
      std::printf("  pass %-24s %8.2f ms\n", t.pass.c_str(), t.milliseconds);
    std::printf("  frame time %.2f ms (mean of %d, including readback)\n", total / o.frames,
                o.frames);
  }
  return image;
}

// --light: only a light the JCF marked movable has uniforms to move; a baked one is code.
std::string moveLights(render::Renderer& renderer,
                       const std::vector<render_cli::LightMove>& moves) {
  for (const auto& move : moves) {
    const bundle::RuntimeLight* light = nullptr;
    for (const auto& l : renderer.bundle().lights)
      if (l.slot == move.slot) light = &l;
    if (!light)
      return "--light " + std::to_string(move.slot) + ": the bundle has no light in slot " +
             std::to_string(move.slot) + " (" + std::to_string(renderer.bundle().lights.size()) +
             " lights)";
    if (!light->movable || !renderer.setLight(move.slot, move.position, light->color))
      return "--light " + std::to_string(move.slot) +
             ": this light is baked into the shaders; set \"movable\": true on it in the JCF "
             "to move it at run time";
  }
  return {};
}

// The scene as seen by a camera turned AZ degrees about the vertical and EL up (scene/orbit.h).
render::Scene orbitedScene(const render::Scene& scene, const render::Renderer& renderer,
                           float azimuthDegrees, float elevationDegrees) {
  constexpr float kRadians = 3.14159265358979f / 180.0f;
  const render::FrameCamera camera = render::frameScene(
      renderer.bundle().camera, scene,
      static_cast<float>(renderer.width()) / static_cast<float>(renderer.height()));
  // Turning the molecule by -angle shows it from a camera turned by +angle.
  return scene::orbited(scene, camera.view, -azimuthDegrees * kRadians,
                        -elevationDegrees * kRadians);
}

std::unique_ptr<render::Renderer> makeRenderer(const render_cli::Labelled& bundlePath,
                                               const render_cli::Options& o,
                                               gles::ProgramBinaryCache* cache,
                                               std::string& error) {
  bundle::ReadResult read = bundle::readBundleFile(bundlePath.path);
  if (!read.bundle) {
    error = bundlePath.path + ": " + read.error;
    return nullptr;
  }
  const gles::ProgramCacheStats before = cache ? cache->stats() : gles::ProgramCacheStats{};
  const auto start = Clock::now();
  auto renderer = render::Renderer::create(*read.bundle, o.width, o.height, error, cache);
  if (!renderer) {
    error = bundlePath.path + ": " + error;
    return nullptr;
  }
  if (error = moveLights(*renderer, o.lights); !error.empty()) {
    error = bundlePath.path + ": " + error;
    return nullptr;
  }
  if (o.stats) {
    std::printf("%s: %zu programs built in %.2f ms", bundlePath.path.c_str(),
                read.bundle->programs.size(), millisecondsSince(start));
    if (cache)
      std::printf(" (program cache: %d loaded, %d compiled%s)",
                  cache->stats().loaded - before.loaded, cache->stats().compiled - before.compiled,
                  cache->driverOffersBinaries() ? "" : ", driver has no binary formats");
    std::printf("\n");
  }
  return renderer;
}

// OUT.png -> OUT-007.png: frame `index`, zero-padded to at least three digits.
std::string frameName(const std::string& output, int index, int count) {
  const std::filesystem::path path(output);
  const int digits = std::max<int>(3, static_cast<int>(std::to_string(count - 1).size()));
  std::string number = std::to_string(index);
  number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  return (path.parent_path() / (path.stem().string() + "-" + number + path.extension().string()))
      .string();
}

int fail(const std::string& error);

// --turntable N: one turn about the vertical axis in N frames, each written as its own PNG.
int writeTurntable(render::Renderer& renderer, const LoadedMolecule& molecule,
                   const render_cli::Options& o, const std::vector<std::string>& inputs) {
  std::string error;
  for (int k = 0; k < o.turntable; ++k) {
    const float azimuth =
        o.azimuth + 360.0f * static_cast<float>(k) / static_cast<float>(o.turntable);
    auto image = renderFrames(
        renderer, orbitedScene(molecule.scene, renderer, azimuth, o.elevation), o, error);
    if (!image) return fail(error);
    const std::string name = frameName(o.output, k, o.turntable);
    error = render_cli::writePng(name, image->width, image->height, image->rgba, inputs);
    if (!error.empty()) return fail(error);
  }
  std::cout << frameName(o.output, 0, o.turntable) << " .. "
            << frameName(o.output, o.turntable - 1, o.turntable) << ": " << o.turntable
            << " frames of one turn, " << renderer.width() << "x" << renderer.height() << "\n";
  return 0;
}

int fail(const std::string& error) {
  std::cerr << "jcf-render: " << error << "\n";
  return 1;
}

}  // namespace

namespace {

// The name this program had before 0.1 (see CMakeLists.txt: a link for one release).
void noticeOldName(const char* argv0) {
  if (argv0 && std::filesystem::path(argv0).filename() == "molrender")
    std::cerr << "molrender: note: molrender is now called jcf-render (the old name is Mol*'s "
                 "renderer on npm); this name goes away after 0.1\n";
}

int run(int argc, char** argv) {
  noticeOldName(argc > 0 ? argv[0] : nullptr);
  render_cli::Options options;
  std::string error;
  if (!render_cli::parseOptions(argc, argv, options, error)) {
    std::cerr << "jcf-render: " << error << "\n\n" << render_cli::kUsage;
    return 2;
  }
  // The output may not be an input, a directory or a device: a usage error, before any work.
  std::vector<std::string> inputs;
  for (const auto& list : {options.bundles, options.molecules})
    for (const auto& l : list) inputs.push_back(l.path);
  if (std::string e = fileio::checkOutputPath(options.output, inputs); !e.empty()) {
    std::cerr << "jcf-render: " << e << "\n";
    return 2;
  }
  // Everything that can fail on input is read before the GL context exists.
  std::vector<LoadedMolecule> molecules;
  for (const auto& m : options.molecules) {
    auto loaded = loadMolecule(m.path, options.model, error);
    if (!loaded) return fail(error);
    molecules.push_back(std::move(*loaded));
  }
  auto context = gles::HeadlessContext::create(error);
  if (!context) return fail("no OpenGL ES 3 context: " + error);
  render_cli::keptContext = new gles::HeadlessContext(std::move(*context));
  if (options.stats)
    std::printf("context: %s, %s (%s)\n", render_cli::keptContext->renderer().c_str(),
                render_cli::keptContext->version().c_str(),
                render_cli::keptContext->platform().c_str());
  std::optional<gles::ProgramBinaryCache> cache;
  if (!options.programCache.empty()) cache.emplace(options.programCache);
  gles::ProgramBinaryCache* cachePointer = cache ? &*cache : nullptr;

  if (options.turntable > 0) {
    auto renderer = makeRenderer(options.bundles[0], options, cachePointer, error);
    if (!renderer) return fail(error);
    return writeTurntable(*renderer, molecules[0], options, inputs);
  }
  std::vector<std::vector<render_cli::Image>> cells(molecules.size());
  for (const auto& b : options.bundles) {
    auto renderer = makeRenderer(b, options, cachePointer, error);
    if (!renderer) return fail(error);
    for (std::size_t m = 0; m < molecules.size(); ++m) {
      auto image = renderFrames(
          *renderer,
          orbitedScene(molecules[m].scene, *renderer, options.azimuth, options.elevation), options,
          error);
      if (!image) return fail(error);
      cells[m].push_back(std::move(*image));
    }
  }
  if (cache && !cache->stats().lastWriteError.empty())
    std::cerr << "jcf-render: warning: program cache: " << cache->stats().lastWriteError << "\n";

  render_cli::Image out;
  if (options.sheet) {
    render_cli::SheetLayout layout;
    layout.title = options.title;
    for (const auto& b : options.bundles) layout.columnLabels.push_back(b.label);
    for (const auto& m : options.molecules) layout.rowLabels.push_back(m.label);
    out = render_cli::composeSheet(layout, cells);
  } else {
    out = std::move(cells[0][0]);
  }
  error = render_cli::writePng(options.output, out.width, out.height, out.rgba, inputs);
  if (!error.empty()) return fail(error);
  if (options.sheet) {
    std::cout << options.output << ": " << options.bundles.size() << " styles x "
              << molecules.size() << " molecules, " << out.width << "x" << out.height << "\n";
  } else {
    std::cout << options.output << ": " << molecules[0].atoms << " atoms, " << molecules[0].bonds
              << " bonds, " << out.width << "x" << out.height << "\n";
  }
  return 0;
}

}  // namespace

// The last resort, not the error handling: readers and the renderer report errors as values;
// this only turns what would be an abort (an exhausted memory cap) into a message.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "jcf-render: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "jcf-render: internal error: " << e.what() << "\n";
  }
  return 1;
}
