#include "property_check.h"

#include "jcf/bundle/codec.h"
#include "jcf/gles/gl_error.h"
#include "jcf/render/renderer.h"
#include "jcf/validate.h"
#include "nan_probe.h"
#include "pipeline/compile_config.h"

namespace jcf::property {

std::string_view stageName(Stage stage) {
  switch (stage) {
    case Stage::Validate:
      return "validate";
    case Stage::Compile:
      return "compile";
    case Stage::WriteBundle:
      return "writeBundle";
    case Stage::ReadBundle:
      return "readBundle";
    case Stage::CreateRenderer:
      return "createRenderer";
    case Stage::Render:
      return "render";
    case Stage::GlError:
      return "glError";
    case Stage::Probe:
      return "nanProbe";
    case Stage::NonFinite:
      return "nonFinite";
    case Stage::Passed:
      return "passed";
  }
  return "unknown";
}

CheckOutcome checkJcf(const nlohmann::json& config, const render::Scene& scene,
                      const CheckOptions& options) {
  CheckOutcome outcome;
  auto fail = [&](Stage stage, std::string message) {
    outcome.stage = stage;
    outcome.message = std::move(message);
    return outcome;
  };
  auto done = [&](Stage stage) { return options.lastStage == stage; };

  const std::string text = config.dump(2);
  LoadResult loaded = loadConfigText(text, "property.json");
  if (!loaded.config) return fail(Stage::Validate, formatText(loaded.diagnostics));
  if (done(Stage::Validate)) return outcome;

  pipeline::CompileOutput compiled = pipeline::compileConfig(*loaded.config, text, "property.json");
  if (!compiled.ok()) return fail(Stage::Compile, spirv::formatDiagnostics(compiled.diagnostics));
  outcome.compilerVersion = compiled.bundle.compilerVersion;
  if (done(Stage::Compile)) return outcome;

  std::vector<std::uint8_t> bytes = bundle::writeBundle(compiled.bundle);
  if (bytes.empty()) return fail(Stage::WriteBundle, "writeBundle returned no bytes");
  if (done(Stage::WriteBundle)) return outcome;

  bundle::ReadResult read = bundle::readBundle(bytes);
  if (!read.bundle) return fail(Stage::ReadBundle, read.error);
  if (done(Stage::ReadBundle)) return outcome;

  CheckOutcome rendering = checkRendering(*read.bundle, scene, options);
  rendering.compilerVersion = outcome.compilerVersion;
  return rendering;
}

CheckOutcome checkRendering(const bundle::Bundle& bundle, const render::Scene& scene,
                            const CheckOptions& options) {
  CheckOutcome outcome;
  auto fail = [&](Stage stage, std::string message) {
    outcome.stage = stage;
    outcome.message = std::move(message);
    return outcome;
  };
  auto done = [&](Stage stage) { return options.lastStage == stage; };

  // Errors left by an earlier config must not be blamed on this one.
  (void)gles::checkGlError("before");
  std::string error;
  auto renderer = render::Renderer::create(bundle, options.width, options.height, error);
  if (!renderer) return fail(Stage::CreateRenderer, error);
  if (done(Stage::CreateRenderer)) return outcome;

  if (std::string e = renderer->render(scene); !e.empty()) return fail(Stage::Render, e);
  if (done(Stage::Render)) return outcome;
  if (std::string e = gles::checkGlError("frame"); !e.empty()) return fail(Stage::GlError, e);
  if (done(Stage::GlError)) return outcome;
  renderer.reset();

  stability::ProbeReport probe =
      stability::probeAllPasses(bundle, scene, options.width, options.height);
  if (!probe.error.empty()) return fail(Stage::Probe, probe.error);
  if (probe.nonFinite() > 0)
    return fail(Stage::NonFinite, "non-finite pixels: " + probe.describe());
  return outcome;
}

}  // namespace jcf::property
