#pragma once
// Finds NaN and Inf pixels in any pass of a bundle. Every render target is RGBA8, R8 or
// depth, and what a NaN becomes there is undefined, so a probe rewrites one pass's fragment
// shader to write 1 where any of its outputs (or gl_FragDepth) is not finite and 0 elsewhere,
// runs the frame up to that pass and reads its targets back.

#include <cstddef>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/render/scene.h"

namespace jcf::stability {

// The fragment shader `source` (emitted ESSL 300) with the original main renamed and a new
// main that runs it and replaces every written output by the non-finite flag.
std::string probeFragment(const std::string& source);

// A copy of `bundle` that ends at pass `pass`, whose program is the probe of its own.
bundle::Bundle probeBundle(const bundle::Bundle& bundle, std::size_t pass);

struct PassProbe {
  std::string pass;
  std::size_t nonFinite = 0;  // flagged pixels over all colour targets of the pass
  bool probed = false;        // false for depth-only passes (shadow maps): nothing to read
};

struct ProbeReport {
  std::string error;  // a renderer error; empty when every probe ran
  std::vector<PassProbe> passes;
  std::size_t nonFinite() const;
  std::string describe() const;  // "pass: count" for every pass with flagged pixels
};

// Probes every pass of `bundle` rendering `scene` at width x height (a current context needed).
ProbeReport probeAllPasses(const bundle::Bundle& bundle, const render::Scene& scene, int width,
                           int height);

}  // namespace jcf::stability
