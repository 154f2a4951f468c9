#pragma once
// Specialization constants of shader_src/surface/*, by the names the shaders give them.

#include <cstdint>
#include <string_view>

#include "jcf/model.h"
#include "variants/program_request.h"

namespace jcf::plan {

// surface.frag's PASS_MODE. Geometry and HullGeometry draw the single-sampled depth (and
// normals) the post effects read under MSAA, from the camera, with no lighting.
enum class SurfacePassMode : std::int32_t {
  Colour = 0,
  Hull = 1,
  DepthOnly = 2,
  Geometry = 3,
  HullGeometry = 4
};

using variants::Constants;

// Constants of one surface program: object geometry, shading model, lights, outline.
// `linearOutput`: the colour target is sRGB storage, which encodes on write.
Constants surfaceConstants(const Config& config, std::string_view object, const ShaderDef& shader,
                           SurfacePassMode mode, bool writeNormal, bool linearOutput);
// Depth-only program drawing `object` with the given projection: into a shadow map, or the
// camera's depth prepass.
Constants depthConstants(std::string_view object, bool orthographic);
// The camera's geometry prepass of `object`: depth, and with `normals` its view-space normal
// into colour attachment 0. `hullSize` > 0: the object's inverted hull of that size instead
// (its depth; "no surface" in the normal).
Constants geometryConstants(const Config& config, std::string_view object, bool normals,
                            double hullSize);

// A light whose shadow darkens anything: shadow mode set and strength above 0. A strength-0
// shadow changes no pixel, so it gets no map, no pass and no code.
bool castsShadow(const Light& light);

// Samples per pixel of the scene targets: the camera's "msaa", already defaulted from the
// budget profile by the caller; 0 (unset) draws single-sampled.
inline std::uint32_t msaaSamples(const Config& config) {
  return config.camera.msaa > 1 ? static_cast<std::uint32_t>(config.camera.msaa) : 1u;
}

// sRGB byte -> the shaders' linear space (the exact transfer function, jcf/bundle/srgb.h).
float toLinear(std::uint8_t c);

}  // namespace jcf::plan
