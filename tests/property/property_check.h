#pragma once
// The property every valid JCF must have: it compiles, its bundle survives writeBundle and
// readBundle, the renderer builds it and draws a frame of a real molecule without a GL error
// or an error string, and no pass writes a NaN or Inf (the NaN probe of tests/stability).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "jcf/bundle/bundle.h"
#include "jcf/render/scene.h"

namespace jcf::property {

// The stages in the order they run; a config fails at the first one that does not hold.
enum class Stage {
  Validate,        // loadConfigText rejected it: a generator bug, not a compiler bug
  Compile,         // pipeline::compileConfig reported errors
  WriteBundle,     // bundle::writeBundle returned nothing
  ReadBundle,      // bundle::readBundle refused the bytes jcfc wrote
  CreateRenderer,  // render::Renderer::create failed
  Render,          // Renderer::render returned an error
  GlError,         // the GL error queue was not empty after the frame
  Probe,           // a NaN-probe frame failed to build or draw
  NonFinite,       // some pass wrote NaN or Inf
  Passed,
};

std::string_view stageName(Stage stage);

struct CheckOutcome {
  Stage stage = Stage::Passed;  // Passed, or where it failed
  std::string message;          // what that stage said
  std::string compilerVersion;  // from the compiled bundle ("" before Compile succeeded)
  bool passed() const { return stage == Stage::Passed; }
};

struct CheckOptions {
  int width = 48, height = 36;
  // Stages after this one are not run: a shrinker chasing a ReadBundle failure need not render.
  Stage lastStage = Stage::NonFinite;
};

// Needs a current GLES 3.0 context.
CheckOutcome checkJcf(const nlohmann::json& config, const render::Scene& scene,
                      const CheckOptions& options = {});

// The stages from CreateRenderer on, for a bundle as readBundle returned it.
CheckOutcome checkRendering(const bundle::Bundle& bundle, const render::Scene& scene,
                            const CheckOptions& options = {});

}  // namespace jcf::property
