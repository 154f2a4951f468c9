#pragma once
// The proof that a bundle runs on any OpenGL ES 3.0 device: what the runtime will do with it is
// legal and fully determined. jcfc runs it before writing (a failure is a compiler bug, never a
// bundle on disk); Renderer::create runs it again, so the runtime refuses what it could not
// execute instead of drawing a wrong picture. (readBundle does not: tools read and inspect
// any well-formed bundle.)

#include <string>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// ES 3.0's guaranteed minimums the check holds bundles to (a phone may give no more).
inline constexpr std::uint32_t kEs3MaxDrawBuffers = 4;
inline constexpr std::uint32_t kEs3MaxTextureUnits = 16;  // fragment stage
inline constexpr std::uint32_t kEs3MaxTextureSize = 2048;
// GL_MAX_SAMPLES: ES 3.0 guarantees 4 for every non-integer colour-renderable and depth format.
inline constexpr std::uint32_t kEs3MaxSamples = 4;

// "" when every pass can run, otherwise the first problem, naming the pass and its program:
// - every pass input is a sampler its program declares, every sampler is fed exactly once,
//   with a sampler state its type and the texture's format allow (a sampler2DShadow reads a
//   depth target through a comparison; a plain depth read is NEAREST);
// - every uniform's meaning fits its GLSL type and names a target or light that exists;
// - every target is written (or is uploaded data) before a pass reads it or depth-tests
//   against it, no pass reads what it writes, and the output is written;
// - the render passes cover the passes in order; the passes of one share its attachments and
//   only its first clears; a resolve is alone; a render pass invalidates only its own
//   attachments (a resolve: its sources), never the output, and nothing reads, resolves or
//   draws over an invalidated target before a pass clears or rewrites it;
// - attachments are renderable in core ES 3.0 (no RGBA16F), at most 4, of one size, a depth
//   target in the depth slot only; fixed sizes within 2048;
// - each program's attributes are exactly what the runtime feeds for the pass's object
//   (vertex_layout.h), and a full-screen pass has none.
std::string checkExecutable(const Bundle& bundle);

// Every pass a render pass of its own, nothing invalidated: the plan for a bundle whose passes a
// tool or test has edited by hand. Correct, never the cheapest (jcfc plans its own).
inline std::vector<RenderPass> separateRenderPasses(const Bundle& bundle) {
  std::vector<RenderPass> out;
  for (std::size_t i = 0; i < bundle.passes.size(); ++i)
    out.push_back({static_cast<std::uint32_t>(i), 1, {}});
  return out;
}

}  // namespace jcf::bundle
