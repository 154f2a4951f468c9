#pragma once
// The shading reference's parameters from the same JCF the GPU bundle was compiled from, in
// double (jcfc rounds them to float constants), plus the one value the JCF does not set: the
// ambient term, read from the uber-shader jcfc embeds.

#include <string>
#include <string_view>

#include "jcf/model.h"
#include "jcf/reference/surface_shading.h"

namespace jcf::reference {

struct ShadingFromConfig {
  ShadingParams params;
  std::string error;  // non-empty: the reference cannot stand for this shader
};

// The shading of scene object `object` ("atom" or "connector") under `config`.
ShadingFromConfig shadingFromConfig(const Config& config, std::string_view object);

}  // namespace jcf::reference
