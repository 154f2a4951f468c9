#pragma once
// Which depth format a sampled depth target gets: 16 bits (half the bytes to store and read
// back) where one level is far finer than anything that compares depths, else 24 bits. The
// multisampled depth, never sampled and never written back, is always 24-bit.

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"

namespace jcf::plan {

// The largest step of a 16-bit depth buffer below which depth16 is used, in radii of the drawn
// sphere: an SSAO radius or a DoF border is a sizeable fraction of a radius, and impostor
// intersections move by less than a pixel.
inline constexpr double kMaxDepth16Step = 1e-4;

// One 16-bit level at the far plane, in drawn radii, of the camera the runtime frames
// (runtime/render/camera.cpp: distance margin / sin(fov / 2) on a landscape image, near and far
// 1.05 radii around the centre, near at least distance / 1000).
double sceneDepth16Step(const Camera& camera);

// The post effects' scene depth: depth16 when its step is within kMaxDepth16Step.
bundle::TargetFormat sceneDepthFormat(const Camera& camera);

// A shadow map: depth16 for a directional light, whose orthographic map spans about 2.1 radii
// (a level is 3e-5 radii, far below the receiver bias of a texel); depth24 for a point light,
// whose perspective map may start close to the light (a movable one can go anywhere).
bundle::TargetFormat shadowMapFormat(const Light& light);

}  // namespace jcf::plan
