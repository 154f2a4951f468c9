#pragma once
// Translation validation of specialization: the same bundle with every program replaced by its
// unspecialized uber-shader, each specialization constant fed as a uniform of the value the
// planner chose (or the shader's default). Rendering both and comparing proves that no
// specialization changed what the JCF asked for.

#include <string>

#include "jcf/bundle/bundle.h"
#include "pipeline/compile_config.h"

namespace jcf::translation {

struct UnspecializedResult {
  bundle::Bundle bundle;
  std::string error;  // empty on success
};

// `compiled` must be ok(). The unspecialized shaders still declare every light slot's shadow
// sampler (and the SSAO apply its uDepth); those the plan does not feed read a 1x1 depth
// texture that a first pass clears, so the bundle stays executable (the branches that would
// read them are off at run time). On an error the bundle is empty.
UnspecializedResult unspecializedBundle(const pipeline::CompileOutput& compiled);

}  // namespace jcf::translation
