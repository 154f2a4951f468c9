// An app's use of the installed runtime: load the bundle its build compiled, read a molecule,
// render one frame headless and report how much of it the molecule covers.
//   render_style BUNDLE MOLECULE
#include <cstdio>
#include <string>

#include "jcf/bundle/codec.h"
#include "jcf/gles/headless_context.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/render/renderer.h"
#include "jcf/scene/molecule_scene.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: render_style BUNDLE MOLECULE\n");
    return 2;
  }
  jcf::bundle::ReadResult bundle = jcf::bundle::readBundleFile(argv[1]);
  jcf::molecule::ReadResult molecule = jcf::molecule::readMolecule(argv[2]);
  if (!bundle.bundle || !molecule.molecule) {
    std::fprintf(stderr, "render_style: %s%s\n", bundle.error.c_str(), molecule.error.c_str());
    return 1;
  }
  std::string error;
  auto created = jcf::gles::HeadlessContext::create(error);
  if (!created) {
    std::fprintf(stderr, "render_style: %s\n", error.c_str());
    return 1;
  }
  // Never destroyed, as jcf-render does: eglTerminate makes Mesa unload its driver, whose
  // remaining allocations a leak checker would then report; the OS reclaims it at exit.
  static auto* context = new jcf::gles::HeadlessContext(std::move(*created));
  (void)context;
  constexpr int kSize = 96;
  auto renderer = jcf::render::Renderer::create(*bundle.bundle, kSize, kSize, error);
  if (!renderer || !(error = renderer->render(jcf::scene::sceneOf(*molecule.molecule))).empty()) {
    std::fprintf(stderr, "render_style: %s\n", error.c_str());
    return 1;
  }
  const auto pixels = renderer->readOutput();
  int covered = 0;
  for (std::size_t i = 0; i + 3 < pixels.size(); i += 4)  // the background of the style is white
    covered += pixels[i] != 255 || pixels[i + 1] != 255 || pixels[i + 2] != 255;
  std::printf("rendered %d of %d pixels\n", covered, kSize * kSize);
  return covered > 0 ? 0 : 1;
}
