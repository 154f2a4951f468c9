#pragma once
// Specialization constants of shader_src/surface/*: one place that knows their ids.

#include <cstdint>
#include <map>
#include <string_view>

#include "jcf/model.h"
#include "jcf/spirv/types.hpp"

namespace jcf::plan {

enum class SurfacePassMode : std::int32_t { Colour = 0, Hull = 1, DepthOnly = 2 };

using Constants = std::map<std::uint32_t, spirv::SpecValue>;

// Constants of one surface program: object geometry, shading model, lights, outline.
Constants surfaceConstants(const Config& config, std::string_view object, const ShaderDef& shader,
                           SurfacePassMode mode, bool writeNormal);
// Depth-only program drawing `object` into a shadow map with the given projection.
Constants shadowConstants(std::string_view object, bool orthographic);

// sRGB byte -> the shaders' linear space (gamma 2, matching their sqrt() encode).
float toLinear(std::uint8_t c);

}  // namespace jcf::plan
