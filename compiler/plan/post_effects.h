#pragma once
// Post-effect passes (SSAO, DoF) in the order of mapping.post_effects.

#include <string>
#include <vector>

#include "jcf/model.h"
#include "plan/frame_plan.h"

namespace jcf::plan {

// The effects of the chain that change the picture, in order. An effect that is the identity
// (SSAO intensity 0, DoF with everything in focus) is left out, and `skipped` says why.
std::vector<const ShaderDef*> activePostEffects(const Config& config,
                                                std::vector<std::string>& skipped);

// `sceneColor`/`sceneDepth`/`normals` are the targets the surfaces wrote ("" when absent).
// The last effect writes the output. Nothing is planned when `active` is empty.
void planPostEffects(const Config& config, const std::vector<const ShaderDef*>& active,
                     const std::string& sceneColor, const std::string& sceneDepth,
                     const std::string& normals, FramePlan& plan);

}  // namespace jcf::plan
