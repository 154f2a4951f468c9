#pragma once
// Post-effect passes (SSAO, DoF) in the order of mapping.post_effects.

#include <string>

#include "jcf/model.h"
#include "plan/frame_plan.h"

namespace jcf::plan {

// `sceneColor`/`sceneDepth`/`normals` are the targets the surfaces wrote ("" when absent).
// The last effect writes "output".
void planPostEffects(const Config& config, const std::string& sceneColor,
                     const std::string& sceneDepth, const std::string& normals, FramePlan& plan);

}  // namespace jcf::plan
